#include "poplar/model/sparse_model.h"

#include <algorithm>

#include "poplar/base/errors.h"

namespace poplar::planner {

void SparseModelBuilder::reserve(std::size_t states, std::size_t rows, std::size_t entries) {
    model_.groupStart_.reserve(states + 1);
    model_.rowStart_.reserve(rows + 1);
    model_.rowAction_.reserve(rows);
    model_.column_.reserve(entries);
    model_.prob_.reserve(entries);
}

ActionId SparseModelBuilder::actionId(std::string_view name) {
    auto [it, inserted] = actionIndex_.try_emplace(std::string(name), ActionId(model_.actionNames_.size()));
    if (inserted) model_.actionNames_.emplace_back(name);
    return it->second;
}

void SparseModelBuilder::setActionNames(std::vector<std::string> names) {
    actionIndex_.clear();
    for (std::size_t i = 0; i < names.size(); ++i) actionIndex_.emplace(names[i], ActionId(i));
    model_.actionNames_ = std::move(names);
}

std::size_t SparseModelBuilder::bytesAllocated() const {
    const SparseModel& m = model_;
    return m.groupStart_.capacity() * sizeof(RowId) + m.rowStart_.capacity() * sizeof(std::uint32_t) +
           m.column_.capacity() * sizeof(StateId) + m.prob_.capacity() * sizeof(double) +
           m.rowAction_.capacity() * sizeof(ActionId);
}

void SparseModelBuilder::startState() {
    closeState();
    open_ = true;
}

void SparseModelBuilder::startRow(ActionId action) {
    POPLAR_ASSERT(open_, "startRow before startState");
    POPLAR_ASSERT(action < model_.actionNames_.size(), "unknown action id");
    closeRow();
    model_.rowAction_.push_back(action);
    rowOpen_ = true;
}

void SparseModelBuilder::addEntry(StateId successor, double probability) {
    POPLAR_ASSERT(rowOpen_, "addEntry before startRow");
    model_.column_.push_back(successor);
    model_.prob_.push_back(probability);
}

void SparseModelBuilder::closeRow() {
    if (!rowOpen_) return;
    rowOpen_ = false;
    auto begin = model_.rowStart_.back();
    auto end = model_.column_.size();
    if (merge_ && end - begin > 1) {
        // Sort the row's entries by successor and sum the equal ones.
        std::vector<std::pair<StateId, double>> entries;
        entries.reserve(end - begin);
        for (auto i = begin; i < end; ++i) entries.emplace_back(model_.column_[i], model_.prob_[i]);
        std::sort(entries.begin(), entries.end(), [](auto& a, auto& b) { return a.first < b.first; });
        std::size_t out = begin;
        for (std::size_t i = 0; i < entries.size(); ++i) {
            if (out > begin && model_.column_[out - 1] == entries[i].first) {
                model_.prob_[out - 1] += entries[i].second;
            } else {
                model_.column_[out] = entries[i].first;
                model_.prob_[out] = entries[i].second;
                ++out;
            }
        }
        model_.column_.resize(out);
        model_.prob_.resize(out);
        end = out;
    }
    if (end > UINT32_MAX) throw base::LimitError("model has more than 2^32 transitions");
    model_.rowStart_.push_back(static_cast<std::uint32_t>(end));
}

void SparseModelBuilder::closeState() {
    closeRow();
    if (!open_) return;
    open_ = false;
    if (model_.rowAction_.size() >= UINT32_MAX) throw base::LimitError("model has more than 2^32 choices");
    model_.groupStart_.push_back(static_cast<RowId>(model_.rowAction_.size()));
}

SparseModel SparseModelBuilder::build(StateId initial) && {
    closeState();
    const auto n = model_.numStates();
    POPLAR_ASSERT(initial < n, "initial state out of range");
    for (StateId c : model_.column_) POPLAR_ASSERT(c < n, "successor out of range");
    model_.initial_ = initial;
    return std::move(model_);
}

}  // namespace poplar::planner
