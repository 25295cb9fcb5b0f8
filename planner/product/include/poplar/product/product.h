#pragma once
/// \file
/// Product of a terminating labeled MDP and a PDFA (Definition 4), built by BFS over the reachable part, and the
/// reachability objectives Z_i of the associated multi-objective MDP (Definition 5).

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "poplar/automata/pdfa.h"
#include "poplar/base/errors.h"
#include "poplar/model/labeled_mdp.h"
#include "poplar/model/sparse_model.h"
#include "poplar/product/stochastic_order.h"

namespace poplar::planner {

/// Reports progress (done, total-estimate) of long work; may be empty.
using ProgressFn = std::function<void(std::size_t done, std::size_t total)>;

struct ProductOptions {
    /// The build stops with a LimitError once the product has more states than this.
    std::size_t maxStates = 50'000'000;
    /// The build stops with a LimitError once its arrays hold more bytes than this, or when an allocation fails.
    std::uint64_t maxBytes = UINT64_MAX;
    /// The model's file and line, named by those errors (empty: none).
    base::SourceLocation source;
    ProgressFn progress;
    /// Threads of the implicit product's exploration (ProductSpace); the stored product is built on one.
    std::size_t threads = 1;
};

/// Reachable product MDP x PDFA. Its goal states X_G = {s_bot} x Q have no rows; each carries the class of its q.
struct Product {
    static constexpr std::uint32_t kNotGoal = UINT32_MAX;
    SparseModel model;                     ///< the product's transitions; actions named as in the MDP
    std::vector<StateId> mdpState;         ///< product state -> s
    std::vector<std::uint32_t> pdfaState;  ///< product state -> q
    std::vector<std::uint32_t> goalClass;  ///< product state -> class index for goal states, kNotGoal otherwise
    std::uint32_t numClasses = 0;

    bool isGoal(StateId x) const { return goalClass[x] != kNotGoal; }

    /// Bytes per state, choice and transition of a product, and per (s, q) pair of the dense (s, q) -> x index
    /// that buildProduct allocates for |S| * |Q| pairs: for estimating the memory of a product before building it.
    static constexpr std::size_t kBytesPerState = SparseModel::kBytesPerState + sizeof(decltype(mdpState)::value_type) +
                                                  sizeof(decltype(pdfaState)::value_type) +
                                                  sizeof(decltype(goalClass)::value_type);
    static constexpr std::size_t kBytesPerRow = SparseModel::kBytesPerRow;
    static constexpr std::size_t kBytesPerTransition = SparseModel::kBytesPerEntry;
    static constexpr std::size_t kBytesPerIndexPair = sizeof(StateId);
};

/// Builds the reachable product from x0 = (s0, delta(iota, L(s0))). Propositions are matched by name: MDP
/// propositions the PDFA does not mention are ignored; PDFA propositions the MDP lacks are never true.
Product buildProduct(const LabeledMdp& mdp, const Pdfa& pdfa, const ProductOptions& options = {});

/// Readable "(s, q)" name of product state x.
std::string productStateName(const Product& product, const LabeledMdp& mdp, const Pdfa& pdfa, StateId x);

/// Reachability objectives: objective i is "reach Z_i", Z_i the goal states whose class is in classes[i]. The
/// stochastic orders' objectives are made in orders.h.
struct Objectives {
    StochasticOrder order = StochasticOrder::weak;  ///< the order whose objectives these are
    std::vector<std::string> names;
    std::vector<ClassMask> classes;  ///< Z_i as a class mask

    std::size_t size() const { return names.size(); }
    /// The value vector V_i = sum over classes c in Z_i of outcome[c].
    std::vector<double> valueOf(const std::vector<double>& outcomes) const;
};

}  // namespace poplar::planner
