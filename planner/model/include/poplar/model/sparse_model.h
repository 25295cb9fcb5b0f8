#pragma once
/// \file
/// The one row-grouped CSR transition structure used by every model in poplar: the MDP and the product alike.
/// Row group g holds the choices (rows) of state g; row r holds (column, probability) entries.

#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

namespace poplar::planner {

using StateId = std::uint32_t;
using RowId = std::uint32_t;
using ActionId = std::uint32_t;

/// Immutable row-grouped sparse matrix of an MDP-like model. States with no rows are absorbing (goal) states.
class SparseModel {
  public:
    SparseModel() = default;

    StateId numStates() const { return static_cast<StateId>(groupStart_.size() - 1); }
    RowId numRows() const { return static_cast<RowId>(rowStart_.size() - 1); }
    /// Number of (row, successor) entries with positive probability.
    std::size_t numTransitions() const { return column_.size(); }
    StateId initial() const { return initial_; }

    RowId rowBegin(StateId s) const { return groupStart_[s]; }
    RowId rowEnd(StateId s) const { return groupStart_[s + 1]; }
    std::uint32_t numChoices(StateId s) const { return groupStart_[s + 1] - groupStart_[s]; }

    std::span<const StateId> successors(RowId r) const {
        return {column_.data() + rowStart_[r], column_.data() + rowStart_[r + 1]};
    }
    std::span<const double> probabilities(RowId r) const {
        return {prob_.data() + rowStart_[r], prob_.data() + rowStart_[r + 1]};
    }
    ActionId action(RowId r) const { return rowAction_[r]; }
    const std::string& actionName(RowId r) const { return actionNames_[rowAction_[r]]; }
    const std::vector<std::string>& actionNames() const { return actionNames_; }

    /// Raw arrays for hot loops.
    const std::vector<RowId>& groupStart() const { return groupStart_; }
    const std::vector<std::uint32_t>& rowStart() const { return rowStart_; }
    const std::vector<StateId>& column() const { return column_; }
    const std::vector<double>& prob() const { return prob_; }
    const std::vector<ActionId>& rowAction() const { return rowAction_; }

  private:
    friend class SparseModelBuilder;
    std::vector<RowId> groupStart_{0};
    std::vector<std::uint32_t> rowStart_{0};
    std::vector<StateId> column_;
    std::vector<double> prob_;
    std::vector<ActionId> rowAction_;
    std::vector<std::string> actionNames_;
    StateId initial_ = 0;

  public:
    /// Bytes of the arrays per state, per row and per (row, successor) entry, for memory estimates.
    static constexpr std::size_t kBytesPerState = sizeof(decltype(groupStart_)::value_type);
    static constexpr std::size_t kBytesPerRow =
        sizeof(decltype(rowStart_)::value_type) + sizeof(decltype(rowAction_)::value_type);
    static constexpr std::size_t kBytesPerEntry =
        sizeof(decltype(column_)::value_type) + sizeof(decltype(prob_)::value_type);
};

/// Assembles a SparseModel state by state, row by row. Entries of one row that hit the same successor are merged.
class SparseModelBuilder {
  public:
    SparseModelBuilder() = default;
    /// Pre-size the arrays (optional).
    void reserve(std::size_t states, std::size_t rows, std::size_t entries);

    /// Interns an action name; returns its id.
    ActionId actionId(std::string_view name);
    /// Adopts a whole action-name table (ids are its indices), e.g. when copying another model's actions.
    void setActionNames(std::vector<std::string> names);
    /// When off, addEntry trusts that a row's successors are distinct (faster; e.g. rows copied from a model).
    void setMergeDuplicates(bool merge) { merge_ = merge; }

    /// Opens the row group of the next state (states are numbered in the order they are started).
    void startState();
    /// Opens a new row (choice) of the current state.
    void startRow(ActionId action);
    /// Adds an entry to the current row; probabilities of equal successors are summed when the row closes.
    void addEntry(StateId successor, double probability);

    std::size_t numStartedStates() const { return model_.groupStart_.size() - 1 + (open_ ? 1 : 0); }
    /// The bytes its arrays hold so far (their capacities), for memory limits during a build.
    std::size_t bytesAllocated() const;

    /// Closes the model. Every column must be < the number of states.
    SparseModel build(StateId initial) &&;

  private:
    void closeRow();
    void closeState();
    SparseModel model_;
    std::unordered_map<std::string, ActionId> actionIndex_;
    bool open_ = false;     // a state is open
    bool rowOpen_ = false;  // a row is open
    bool merge_ = true;
};

}  // namespace poplar::planner
