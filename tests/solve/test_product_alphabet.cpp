// What the product accepts of a PDFA: an MDP label outside its alphabet is an error naming the label and a state
// that carries it; a PDFA proposition the model lacks is an error (it would never be true); model propositions the
// PDFA does not mention are ignored and cannot change the product.
#include <catch2/catch.hpp>

#include "poplar/base/errors.h"
#include "poplar/io/pdfa_yaml.h"
#include "poplar/model/mdp_rows.h"
#include "poplar/product/product.h"
#include "poplar/product/product_space.h"

using namespace poplar;
using namespace poplar::planner;

namespace {

// s0 --go--> s1 (label given) --stop--> s_bot (state 2).
LabeledMdp mdpWithLabel(Label label, std::vector<std::string> propositions = {"a", "b"}) {
    SparseModelBuilder b;
    b.startState();
    b.startRow(b.actionId("go"));
    b.addEntry(1, 1.0);
    b.startState();
    b.startRow(b.actionId("stop"));
    b.addEntry(2, 1.0);
    b.startState();
    return LabeledMdp(std::move(b).build(0), std::move(propositions), {0, label, 0}, 2, {"start", "flowers", "end"});
}

Pdfa singletonsPdfa() {
    PdfaSpec s;
    s.source = "ab.pdfa.yaml";
    s.propositions = {"a", "b"};
    s.states = {"n", "seen"};
    const std::vector<std::string> props = s.propositions;
    s.transitions = {{0, Guard::parse("a | b", props), 1, 0},
                     {0, Guard::parse("!a & !b", props), 0, 0},
                     {1, Guard::parse("true", props), 1, 0}};
    s.classNames = {"seen", "none"};
    s.classStates = {{1}, {0}};
    s.better = {{0, 1}};
    s.alphabet = {0, 1, 2};
    s.alphabetLine = 4;
    return Pdfa(std::move(s));
}

// Two states: n until `prop` holds, then seen.
Pdfa seenPdfa(const std::string& prop) {
    PdfaSpec s;
    s.source = "seen.pdfa.yaml";
    s.propositions = {prop};
    s.propositionLines = {3};
    s.states = {"n", "seen"};
    const std::vector<std::string> props = s.propositions;
    s.transitions = {{0, Guard::parse(prop, props), 1, 0},
                     {0, Guard::parse("!" + prop, props), 0, 0},
                     {1, Guard::parse("true", props), 1, 0}};
    s.classNames = {"seen", "none"};
    s.classStates = {{1}, {0}};
    s.better = {{0, 1}};
    return Pdfa(std::move(s));
}

}  // namespace

TEST_CASE("the product meets a label outside the PDFA's alphabet", "[product]") {
    const Pdfa pdfa = singletonsPdfa();
    CHECK(buildProduct(mdpWithLabel(1), pdfa).model.numStates() == 3);
    CHECK_THROWS_WITH(buildProduct(mdpWithLabel(3), pdfa),
                      "ab.pdfa.yaml:4: alphabet: the product meets MDP state flowers with the label a,b, which is "
                      "not in the PDFA's alphabet");
    // The implicit product checks the same, with the same message.
    const LabeledMdp outside = mdpWithLabel(3);
    CHECK_THROWS_WITH(ProductSpace(StoredMdpRows(outside), pdfa),
                      "ab.pdfa.yaml:4: alphabet: the product meets MDP state flowers with the label a,b, which is "
                      "not in the PDFA's alphabet");
}

TEST_CASE("a PDFA proposition the model lacks is an error naming it and the model's propositions", "[product]") {
    CHECK_THROWS_WITH(buildProduct(mdpWithLabel(1, {"tulip", "daisy"}), seenPdfa("tulp")),
                      "seen.pdfa.yaml:3: propositions: proposition 'tulp' does not occur in the model, whose "
                      "propositions are tulip, daisy; it would never be true");
    CHECK_THROWS_AS(buildProduct(mdpWithLabel(1, {"daisy"}), seenPdfa("tulip")), base::InputError);
    const LabeledMdp lacking = mdpWithLabel(1, {"tulip", "daisy"});
    CHECK_THROWS_WITH(ProductSpace(StoredMdpRows(lacking), seenPdfa("tulp")),
                      "seen.pdfa.yaml:3: propositions: proposition 'tulp' does not occur in the model, whose "
                      "propositions are tulip, daisy; it would never be true");
}

TEST_CASE("model propositions the PDFA does not mention leave the product unchanged", "[product]") {
    // With or without the extra proposition, s1 (label tulip) moves the PDFA to seen: (s0,n) (s1,seen) (bot,seen).
    const Product alone = buildProduct(mdpWithLabel(1, {"tulip"}), seenPdfa("tulip"));
    const Product extra = buildProduct(mdpWithLabel(1, {"tulip", "daisy", "orchid"}), seenPdfa("tulip"));
    REQUIRE(alone.model.numStates() == 3);
    CHECK(extra.model.numStates() == alone.model.numStates());
    CHECK(extra.pdfaState == alone.pdfaState);
    CHECK(extra.pdfaState == std::vector<std::uint32_t>{0, 1, 1});
}
