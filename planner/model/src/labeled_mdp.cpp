#include "poplar/model/labeled_mdp.h"

#include <cmath>
#include <deque>

#include "poplar/base/errors.h"

namespace poplar::planner {

std::uint64_t LabeledMdp::bytes() const {
    std::uint64_t out = SparseModel::kBytesPerState * (std::uint64_t{model_.numStates()} + 1) +
                        SparseModel::kBytesPerRow * model_.numRows() +
                        SparseModel::kBytesPerEntry * model_.numTransitions() + labels_.capacity() * sizeof(Label) +
                        stateNames_.capacity() * sizeof(std::string);
    for (const std::string& name : stateNames_)
        if (name.capacity() > std::string().capacity()) out += name.capacity() + 1;  // beyond the inline buffer
    return out;
}

namespace {

void validate(const SparseModel& m, const std::vector<std::string>& props, const std::vector<Label>& labels,
              StateId terminal, const std::vector<std::string>& names) {
    const StateId n = m.numStates();
    auto name = [&](StateId s) { return s < names.size() ? "'" + names[s] + "'" : std::to_string(s); };
    if (props.size() > kMaxPropositions)
        throw base::ModelError("the MDP has " + std::to_string(props.size()) +
                               " propositions; at most 64 are supported");
    if (labels.size() != n)
        throw base::ModelError("the MDP has " + std::to_string(n) + " states but " + std::to_string(labels.size()) +
                               " labels");
    if (!names.empty() && names.size() != n) throw base::ModelError("state names do not match the number of states");
    if (terminal >= n) throw base::ModelError("the termination state is out of range");
    const Label allowed = props.size() == 64 ? ~Label{0} : (Label{1} << props.size()) - 1;
    for (StateId s = 0; s < n; ++s) {
        if ((labels[s] & ~allowed) != 0)
            throw base::ModelError("state " + name(s) + " has a label outside the propositions");
        if (s == terminal) {
            if (m.numChoices(s) != 0) throw base::ModelError("the termination state " + name(s) + " has actions");
            if (labels[s] != 0) throw base::ModelError("the termination state " + name(s) + " must have label epsilon");
            continue;
        }
        if (m.numChoices(s) == 0)
            throw base::ModelError("state " + name(s) + " has no action (only the termination state may)");
        for (RowId r = m.rowBegin(s); r < m.rowEnd(s); ++r) {
            double sum = 0;
            for (double p : m.probabilities(r)) {
                if (!(p > 0.0 && p <= 1.0))
                    throw base::ModelError("state " + name(s) + ", action " + m.actionName(r) + ": probability " +
                                           std::to_string(p) + " is not in (0, 1]");
                sum += p;
            }
            if (std::abs(sum - 1.0) > 1e-9)
                throw base::ModelError("state " + name(s) + ", action " + m.actionName(r) + ": probabilities sum to " +
                                       std::to_string(sum) + ", not 1");
        }
    }
    // The termination state must be reachable from the initial state.
    std::vector<char> seen(n, 0);
    std::deque<StateId> queue{m.initial()};
    seen[m.initial()] = 1;
    while (!queue.empty()) {
        StateId s = queue.front();
        queue.pop_front();
        for (RowId r = m.rowBegin(s); r < m.rowEnd(s); ++r)
            for (StateId t : m.successors(r))
                if (!seen[t]) seen[t] = 1, queue.push_back(t);
    }
    if (!seen[terminal]) throw base::ModelError("the termination state " + name(terminal) + " is not reachable");
}

}  // namespace

LabeledMdp::LabeledMdp(SparseModel model, std::vector<std::string> propositions, std::vector<Label> labels,
                       StateId terminal, std::vector<std::string> stateNames)
    : model_(std::move(model)),
      propositions_(std::move(propositions)),
      labels_(std::move(labels)),
      terminal_(terminal),
      stateNames_(std::move(stateNames)) {
    validate(model_, propositions_, labels_, terminal_, stateNames_);
}

std::string LabeledMdp::stateName(StateId s) const {
    if (s < stateNames_.size()) return stateNames_[s];
    return std::to_string(s);
}

std::string labelToString(Label label, const std::vector<std::string>& propositions) {
    std::string out;
    for (std::size_t i = 0; i < propositions.size(); ++i) {
        if ((label >> i) & 1u) {
            if (!out.empty()) out += ',';
            out += propositions[i];
        }
    }
    return out.empty() ? "{}" : out;
}

}  // namespace poplar::planner
