// The implicit product (ProductSpace) against the stored one (buildProduct) on random models: the same
// reachable pairs, sizes and rows, for any number of threads.
#include <algorithm>
#include <catch2/catch.hpp>
#include <map>
#include <utility>

#include "poplar/base/errors.h"
#include "poplar/io/pdfa_yaml.h"
#include "poplar/model/mdp_rows.h"
#include "poplar/product/product.h"
#include "poplar/product/product_space.h"
#include "random_models.h"

using namespace poplar;
using namespace poplar::planner;

namespace {

/// The stored product's state of each (s, q).
std::map<std::pair<StateId, std::uint32_t>, StateId> pairsOf(const Product& p) {
    std::map<std::pair<StateId, std::uint32_t>, StateId> out;
    for (StateId x = 0; x < p.model.numStates(); ++x) out[{p.mdpState[x], p.pdfaState[x]}] = x;
    return out;
}

/// Every state of `space` is a state of `stored` with the same rows: actions, probabilities and successors
/// (compared as pairs); and the sizes agree.
void checkSameProduct(const ProductSpace& space, const Product& stored, const MdpRows& mdp) {
    REQUIRE(space.numStates() == stored.model.numStates());
    CHECK(space.numRows() == stored.model.numRows());
    CHECK(space.numTransitions() == stored.model.numTransitions());
    const auto pairs = pairsOf(stored);
    CHECK(pairs.at({space.mdpState(space.initial()), space.pdfaState(space.initial())}) == stored.model.initial());
    RowScratch scratch;
    std::vector<StateId> succ;
    for (StateId x = 0; x < space.numStates(); ++x) {
        const StateId s = space.mdpState(x);
        const std::uint32_t q = space.pdfaState(x);
        REQUIRE(space.index(s, q) == x);
        const StateId y = pairs.at({s, q});
        CHECK(space.isGoal(x) == stored.isGoal(y));
        if (space.isGoal(x)) CHECK(space.goalClass(x) == stored.goalClass[y]);
        const StateRows rows = mdp.rows(s, scratch);
        space.successors(rows, q, succ);
        REQUIRE(space.groupStart()[x + 1] - space.groupStart()[x] == stored.model.numChoices(y));
        for (std::size_t k = 0; k < rows.numRows(); ++k) {
            const RowId r = stored.model.rowBegin(y) + RowId(k);
            CHECK(stored.model.action(r) == rows.actions[k]);
            const auto ss = stored.model.successors(r);
            const auto sp = stored.model.probabilities(r);
            REQUIRE(ss.size() == rows.rowStart[k + 1] - rows.rowStart[k]);
            for (std::size_t e = 0; e < ss.size(); ++e) {
                const std::uint32_t at = rows.rowStart[k] + std::uint32_t(e);
                CHECK(sp[e] == rows.probabilities[at]);
                const StateId t = succ[at - rows.rowStart.front()];
                CHECK(stored.mdpState[ss[e]] == space.mdpState(t));
                CHECK(stored.pdfaState[ss[e]] == space.pdfaState(t));
            }
        }
    }
}

}  // namespace

TEST_CASE("implicit product: the stored product's states, rows and sizes on random models", "[space]") {
    for (std::uint64_t seed = 0; seed < 40; ++seed) {
        base::CounterRng rng(seed, 1);
        const LabeledMdp mdp = test::randomLayeredMdp(2 + rng.below(5), 1 + rng.below(6), rng);
        const Pdfa pdfa = test::randomPdfa(rng);
        INFO("seed " << seed);
        const StoredMdpRows rows(mdp);
        REQUIRE(ProductSpace::supports(rows, pdfa));
        const Product stored = buildProduct(mdp, pdfa);
        const ProductSpace space(rows, pdfa);
        checkSameProduct(space, stored, rows);
        // The reachable MDP: the MDP states that some product state lives on.
        std::vector<char> seen(mdp.numStates(), 0);
        std::size_t transitions = 0;
        for (StateId x = 0; x < stored.model.numStates(); ++x)
            if (!seen[stored.mdpState[x]]) {
                seen[stored.mdpState[x]] = 1;
                transitions += mdp.model().rowStart()[mdp.model().rowEnd(stored.mdpState[x])] -
                               mdp.model().rowStart()[mdp.model().rowBegin(stored.mdpState[x])];
            }
        CHECK(space.reachableMdp().states == std::size_t(std::count(seen.begin(), seen.end(), 1)));
        CHECK(space.reachableMdp().transitions == transitions);
        // Successors have larger ids; levels are contiguous ranges from the top down.
        for (std::size_t l = 0; l + 1 < space.levels().numLevels(); ++l)
            CHECK(space.levelRange(l).begin == space.levelRange(l + 1).end);
    }
}

TEST_CASE("implicit product: the same for any number of threads", "[space]") {
    base::CounterRng rng(7, 2);
    const LabeledMdp mdp = test::randomLayeredMdp(12, 40, rng);
    const Pdfa pdfa = test::randomPdfa(rng);
    const StoredMdpRows rows(mdp);
    ProductOptions one, four;
    four.threads = 4;
    const ProductSpace a(rows, pdfa, one), b(rows, pdfa, four);
    REQUIRE(a.numStates() == b.numStates());
    CHECK(a.numTransitions() == b.numTransitions());
    CHECK(a.groupStart() == b.groupStart());
    for (StateId x = 0; x < a.numStates(); ++x) {
        CHECK(a.mdpState(x) == b.mdpState(x));
        CHECK(a.pdfaState(x) == b.pdfaState(x));
    }
}

TEST_CASE("implicit product: --max-states is a LimitError before the states are stored", "[space]") {
    base::CounterRng rng(3, 3);
    const LabeledMdp mdp = test::randomLayeredMdp(6, 8, rng);
    const Pdfa pdfa = test::randomPdfa(rng);
    const StoredMdpRows rows(mdp);
    const std::size_t states = ProductSpace(rows, pdfa).numStates();
    ProductOptions capped;
    capped.maxStates = states - 1;
    CHECK_THROWS_AS(ProductSpace(rows, pdfa, capped), base::LimitError);
    capped.maxStates = states;
    CHECK(ProductSpace(rows, pdfa, capped).numStates() == states);
}

TEST_CASE("implicit product: a memory budget below its arrays is a LimitError at the model's file", "[space]") {
    base::CounterRng rng(4, 4);
    const LabeledMdp mdp = test::randomLayeredMdp(6, 8, rng);
    const Pdfa pdfa = test::randomPdfa(rng);
    const StoredMdpRows rows(mdp);
    const ProductSpace space(rows, pdfa);
    ProductOptions limited;
    limited.source = base::SourceLocation{"model.tra", 1, ""};
    // Below the per-MDP-state arrays, or below the per-product-state ones; enough for both.
    const std::uint64_t perMdp = std::uint64_t{mdp.numStates()} * ProductSpace::kBytesPerMdpState;
    const std::uint64_t perProduct = std::uint64_t{space.numStates()} * ProductSpace::kBytesPerState;
    limited.maxBytes = perMdp - 1;
    CHECK_THROWS_AS(ProductSpace(rows, pdfa, limited), base::LimitError);
    limited.maxBytes = perProduct - 1;
    CHECK_THROWS_WITH(ProductSpace(rows, pdfa, limited), Catch::Matchers::StartsWith("model.tra:1: "));
    limited.maxBytes = std::max(perMdp, perProduct);
    CHECK(ProductSpace(rows, pdfa, limited).numStates() == space.numStates());
}

TEST_CASE("implicit product: a cyclic MDP is not supported", "[space]") {
    SparseModelBuilder b;
    const ActionId go = b.actionId("go"), stop = b.actionId("stop");
    b.startState();  // 0 -> 1 or stop; 1 -> 0
    b.startRow(go);
    b.addEntry(1, 1.0);
    b.startRow(stop);
    b.addEntry(2, 1.0);
    b.startState();
    b.startRow(go);
    b.addEntry(0, 1.0);
    b.startState();
    const LabeledMdp mdp(std::move(b).build(0), {"a"}, {0, 0, 0}, 2);
    base::CounterRng rng(1, 4);
    CHECK_FALSE(ProductSpace::supports(StoredMdpRows(mdp), test::randomPdfa(rng)));
}

TEST_CASE("reachable classes of the garden's PDFA", "[space]") {
    const Pdfa pdfa = loadPdfa(std::string(POPLAR_SOURCE_DIR) + "/scenarios/garden.pdfa.yaml");
    // Classes p1 (q2), p2 (q4), p3 (q1), p4 (q0, q3, q5); q2 and q4 absorb.
    const std::vector<ClassMask> reach = reachableClasses(pdfa);
    CHECK(reach == std::vector<ClassMask>{0b1111, 0b0101, 0b0001, 0b1010, 0b0010, 0b1010});
}
