#pragma once
// Random acyclic terminating labeled MDPs and random PDFAs over the propositions a and b: the inputs of the
// implicit-product tests (tests/product) and of the solver's comparisons of implicit and stored products
// (tests/solve).

#include <algorithm>
#include <string>
#include <vector>

#include "poplar/automata/pdfa.h"
#include "poplar/base/random.h"
#include "poplar/io/pdfa_yaml.h"
#include "poplar/model/labeled_mdp.h"
#include "poplar/model/sparse_model.h"

namespace poplar::test {

/// An acyclic MDP in `layers` layers of up to `width` states above the termination state (state 0). Each state
/// has up to three actions of one to three distinct successors in lower layers (mostly the next one, sometimes
/// further down or the termination state), and every state of layer 1 can only stop. The initial state is drawn
/// from the top layer, so part of the model is unreachable. Labels are random over {a, b}.
inline planner::LabeledMdp randomLayeredMdp(std::size_t layers, std::size_t width, base::CounterRng& rng) {
    std::vector<std::vector<planner::StateId>> layer{{0}};
    planner::StateId next = 1;
    for (std::size_t l = 1; l <= layers; ++l) {
        layer.emplace_back();
        const std::size_t count = 1 + rng.below(width);
        for (std::size_t k = 0; k < count; ++k) layer.back().push_back(next++);
    }
    planner::SparseModelBuilder b;
    const planner::ActionId stop = b.actionId("stop");
    std::vector<planner::ActionId> moves;
    for (const char* a : {"m0", "m1", "m2"}) moves.push_back(b.actionId(a));
    std::vector<planner::Label> labels(next, 0);
    b.startState();  // the termination state
    for (std::size_t l = 1; l <= layers; ++l)
        for (planner::StateId s : layer[l]) {
            labels[s] = rng.below(4);
            b.startState();
            if (l == 1 || rng.uniform() < 0.3) {
                b.startRow(stop);
                b.addEntry(0, 1.0);
            }
            if (l == 1) continue;
            const std::size_t actions = 1 + rng.below(3);
            for (std::size_t a = 0; a < actions; ++a) {
                b.startRow(moves[a]);
                const std::size_t k = 1 + rng.below(3);
                std::vector<planner::StateId> to;
                for (std::size_t j = 0; j < k; ++j) {
                    const std::size_t down = rng.uniform() < 0.8 ? l - 1 : rng.below(l);
                    const auto& pool = layer[down];
                    const planner::StateId t = pool[rng.below(pool.size())];
                    if (std::find(to.begin(), to.end(), t) == to.end()) to.push_back(t);
                }
                double sum = 0;
                std::vector<double> w;
                for (std::size_t j = 0; j < to.size(); ++j) sum += w.emplace_back(0.1 + rng.uniform());
                for (std::size_t j = 0; j < to.size(); ++j) b.addEntry(to[j], w[j] / sum);
            }
        }
    const planner::StateId initial = layer[layers][rng.below(layer[layers].size())];
    return planner::LabeledMdp(std::move(b).build(initial), {"a", "b"}, std::move(labels), 0);
}

/// A random PDFA over {a, b} with 2 to 6 states, each state in one of 2 to 4 classes (every class used), and a
/// random preference order over the classes (class i may be preferred to class j only when i < j).
inline planner::Pdfa randomPdfa(base::CounterRng& rng) {
    const std::size_t states = 2 + rng.below(5);
    const std::size_t classes = std::min<std::size_t>(states, 2 + rng.below(3));
    const char* symbols[] = {"!a & !b", "a & !b", "!a & b", "a & b"};
    std::string text = "propositions: [a, b]\nstates: [";
    for (std::size_t q = 0; q < states; ++q) text += (q ? ", q" : "q") + std::to_string(q);
    text += "]\ninitial: q0\ntransitions:\n";
    for (std::size_t q = 0; q < states; ++q)
        for (const char* symbol : symbols)
            text += "  - {from: q" + std::to_string(q) + ", guard: \"" + symbol + "\", to: q" +
                    std::to_string(rng.below(states)) + "}\n";
    std::vector<std::vector<std::size_t>> members(classes);
    for (std::size_t q = 0; q < states; ++q) members[q < classes ? q : rng.below(classes)].push_back(q);
    text += "classes:\n";
    for (std::size_t c = 0; c < classes; ++c) {
        text += "  c" + std::to_string(c) + ": [";
        for (std::size_t k = 0; k < members[c].size(); ++k) text += (k ? ", q" : "q") + std::to_string(members[c][k]);
        text += "]\n";
    }
    text += "better: [";
    bool any = false;
    for (std::size_t j = 0; j < classes; ++j)
        for (std::size_t i = 0; i < j; ++i)
            if (rng.uniform() < 0.4) {
                text += std::string(any ? ", " : "") + "[c" + std::to_string(i) + ", c" + std::to_string(j) + "]";
                any = true;
            }
    text += "]\n";
    return planner::parsePdfa(text, "<random PDFA>");
}

}  // namespace poplar::test
