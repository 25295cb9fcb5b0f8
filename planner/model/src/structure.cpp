#include "poplar/model/structure.h"

#include <algorithm>
#include <deque>

namespace poplar::planner {

std::optional<std::vector<StateId>> topologicalOrder(const SparseModel& m) {
    const StateId n = m.numStates();
    std::vector<std::uint32_t> indegree(n, 0);
    for (StateId c : m.column()) ++indegree[c];
    std::vector<StateId> order;
    order.reserve(n);
    for (StateId s = 0; s < n; ++s)
        if (indegree[s] == 0) order.push_back(s);
    for (std::size_t head = 0; head < order.size(); ++head) {
        const StateId s = order[head];
        for (RowId r = m.rowBegin(s); r < m.rowEnd(s); ++r)
            for (StateId t : m.successors(r))
                if (--indegree[t] == 0) order.push_back(t);
    }
    if (order.size() != n) return std::nullopt;
    return order;
}

std::vector<StateId> improperStates(const SparseModel& m) {
    // Greatest set E of non-goal states in which every state has a row whose successors all stay in E: from E a
    // policy can avoid the goal forever. E is empty iff every policy reaches a goal state with probability 1.
    const StateId n = m.numStates();
    std::vector<char> in(n, 0);
    for (StateId s = 0; s < n; ++s) in[s] = m.numChoices(s) > 0;
    // Count, per state, the rows that stay inside; a row leaves once any successor leaves.
    std::vector<char> rowInside(m.numRows(), 1);
    std::vector<std::uint32_t> insideRows(n, 0);
    std::vector<std::vector<RowId>> predRows(n);
    for (StateId s = 0; s < n; ++s) {
        for (RowId r = m.rowBegin(s); r < m.rowEnd(s); ++r) {
            for (StateId t : m.successors(r)) {
                predRows[t].push_back(r);
                if (!in[t]) rowInside[r] = 0;
            }
            insideRows[s] += rowInside[r];
        }
    }
    std::vector<StateId> rowState(m.numRows());
    for (StateId s = 0; s < n; ++s)
        for (RowId r = m.rowBegin(s); r < m.rowEnd(s); ++r) rowState[r] = s;
    std::deque<StateId> removed;
    for (StateId s = 0; s < n; ++s)
        if (in[s] && insideRows[s] == 0) in[s] = 0, removed.push_back(s);
    while (!removed.empty()) {
        const StateId t = removed.front();
        removed.pop_front();
        for (RowId r : predRows[t]) {
            if (!rowInside[r]) continue;
            rowInside[r] = 0;
            const StateId s = rowState[r];
            if (in[s] && --insideRows[s] == 0) in[s] = 0, removed.push_back(s);
        }
    }
    std::vector<StateId> out;
    for (StateId s = 0; s < n; ++s)
        if (in[s]) out.push_back(s);
    return out;
}

std::optional<Levels> levelsOf(const SparseModel& m) {
    const auto order = topologicalOrder(m);
    if (!order) return std::nullopt;
    std::vector<std::uint32_t> level(m.numStates(), 0);
    std::uint32_t top = 0;
    for (auto it = order->rbegin(); it != order->rend(); ++it) {
        const StateId s = *it;
        if (m.numChoices(s) == 0) continue;
        std::uint32_t l = 0;
        for (RowId r = m.rowBegin(s); r < m.rowEnd(s); ++r)
            for (StateId t : m.successors(r)) l = std::max(l, level[t]);
        level[s] = l + 1;
        top = std::max(top, l + 1);
    }
    Levels out;  // counting sort by level, states in increasing order within one
    out.start.assign(top + 2, 0);
    for (StateId s = 0; s < m.numStates(); ++s) ++out.start[level[s] + 1];
    for (std::size_t l = 1; l < out.start.size(); ++l) out.start[l] += out.start[l - 1];
    out.order.resize(m.numStates());
    std::vector<std::size_t> next(out.start.begin(), out.start.end() - 1);
    for (StateId s = 0; s < m.numStates(); ++s) out.order[next[level[s]]++] = s;
    return out;
}

std::vector<StateId> endComponent(const SparseModel& m) {
    const std::vector<StateId> improper = improperStates(m);
    const StateId n = m.numStates();
    std::vector<char> in(n, 0);
    for (StateId s : improper) in[s] = 1;
    // The graph: from s to the successors of its rows that stay among the improper states.
    auto stays = [&](RowId r) {
        const auto succ = m.successors(r);
        return std::all_of(succ.begin(), succ.end(), [&](StateId t) { return in[t] != 0; });
    };
    std::vector<std::vector<StateId>> next(n);
    for (StateId s : improper)
        for (RowId r = m.rowBegin(s); r < m.rowEnd(s); ++r)
            if (stays(r)) next[s].insert(next[s].end(), m.successors(r).begin(), m.successors(r).end());

    // Tarjan's strongly connected components, iteratively; a component is bottom when no edge leaves it.
    constexpr std::uint32_t kUnseen = UINT32_MAX;
    std::vector<std::uint32_t> order(n, kUnseen), low(n, 0), component(n, kUnseen);
    std::vector<StateId> stack;
    std::vector<std::pair<StateId, std::size_t>> calls;  // (state, next edge to look at)
    std::uint32_t counter = 0, components = 0;
    std::vector<std::vector<StateId>> members;
    for (StateId root : improper) {
        if (order[root] != kUnseen) continue;
        calls.push_back({root, 0});
        order[root] = low[root] = counter++;
        stack.push_back(root);
        while (!calls.empty()) {
            auto& [s, edge] = calls.back();
            if (edge < next[s].size()) {
                const StateId t = next[s][edge++];
                if (order[t] == kUnseen) {
                    order[t] = low[t] = counter++;
                    stack.push_back(t);
                    calls.push_back({t, 0});
                } else if (component[t] == kUnseen) {
                    low[s] = std::min(low[s], order[t]);
                }
                continue;
            }
            const StateId done = s;
            calls.pop_back();
            if (!calls.empty()) low[calls.back().first] = std::min(low[calls.back().first], low[done]);
            if (low[done] != order[done]) continue;
            std::vector<StateId>& c = members.emplace_back();
            StateId t;
            do {
                t = stack.back();
                stack.pop_back();
                component[t] = components;
                c.push_back(t);
            } while (t != done);
            ++components;
        }
    }
    std::vector<StateId> best;
    for (const std::vector<StateId>& c : members) {
        const bool bottom = std::all_of(c.begin(), c.end(), [&](StateId s) {
            return std::all_of(next[s].begin(), next[s].end(), [&](StateId t) { return component[t] == component[s]; });
        });
        if (bottom && (best.empty() || *std::min_element(c.begin(), c.end()) < best.front())) {
            best = c;
            std::sort(best.begin(), best.end());
        }
    }
    return best;
}

}  // namespace poplar::planner
