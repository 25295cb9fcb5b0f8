#pragma once
// What building a product will allocate, estimated from the MDP and PDFA sizes before it is built (plan, export).

#include <cstddef>
#include <cstdint>
#include <string>

#include "model_source.h"
#include "poplar/automata/pdfa.h"
#include "poplar/model/labeled_mdp.h"
#include "poplar/product/product.h"

namespace poplar::cli {

/// Upper bounds for the product of an MDP with |S| states and a PDFA with |Q| states: at most
/// min(|S| * |Q|, maxStates) states; choices and transitions are |Q| times the MDP's, scaled down by the same
/// fraction when maxStates caps the states.
struct ProductEstimate {
    std::uint64_t pairs = 0;  ///< |S| * |Q|: the dense (s, q) -> product state index of the build
    std::uint64_t states = 0, rows = 0, transitions = 0;
    /// The bytes of the build's (s, q) index.
    std::uint64_t indexBytes() const { return planner::Product::kBytesPerIndexPair * pairs; }
    /// The index and the product's arrays (Product's bytes per state, choice and transition).
    std::uint64_t bytes() const {
        return indexBytes() + planner::Product::kBytesPerState * states + planner::Product::kBytesPerRow * rows +
               planner::Product::kBytesPerTransition * transitions;
    }
};

ProductEstimate estimateProduct(const planner::LabeledMdp& mdp, const planner::Pdfa& pdfa, std::size_t maxStates);

/// One line for verbose mode: the bounds and the bytes in MiB.
std::string describe(const ProductEstimate& estimate);

/// Before a product is built: prints describe(estimate) when `verbose`, and throws LimitError at the model's file
/// and line when the dense index alone, which the build allocates in full, exceeds the model's memory budget
/// (--max-memory; the build would otherwise end in std::bad_alloc or be killed).
void announceProduct(const LoadedModel& model, std::size_t maxStates, bool verbose);

}  // namespace poplar::cli
