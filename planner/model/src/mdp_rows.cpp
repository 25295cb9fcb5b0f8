#include "poplar/model/mdp_rows.h"

#include "poplar/base/errors.h"

namespace poplar::planner {

void RowScratch::clear() {
    actions.clear();
    rowStart.assign(1, 0);
    successors.clear();
    probabilities.clear();
}

void RowScratch::startRow(ActionId action) {
    actions.push_back(action);
    rowStart.push_back(rowStart.back());
}

void RowScratch::add(StateId successor, double probability) {
    successors.push_back(successor);
    probabilities.push_back(probability);
    ++rowStart.back();
}

StoredMdpRows::StoredMdpRows(const LabeledMdp& mdp) : mdp_(mdp), levels_(levelsOf(mdp.model())) {}

StateRows StoredMdpRows::rows(StateId s, RowScratch&) const {
    const SparseModel& m = mdp_.model();
    const RowId begin = m.rowBegin(s), end = m.rowEnd(s);
    return {std::span<const ActionId>(m.rowAction().data() + begin, end - begin),
            std::span<const std::uint32_t>(m.rowStart().data() + begin, end - begin + 1), m.column().data(),
            m.prob().data()};
}

}  // namespace poplar::planner
