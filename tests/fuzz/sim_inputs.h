#pragma once
// How one fuzz input is fed to the scenario parser and, for small gardens, on to the garden MDP and the product;
// shared by tests/fuzz/fuzz_scenario.cpp and the regression test tests/garden/test_fuzz_regressions.cpp (see
// planner_inputs.h for the contract: only InputError may escape).

#include <cstdint>
#include <string>
#include <string_view>

#include "poplar/garden/garden_mdp.h"
#include "poplar/garden/scenario.h"
#include "poplar/product/product.h"

namespace poplar::fuzz {

/// Two PDFA states: `flower` not yet seen, seen (better).
inline planner::Pdfa firstSightPdfa(const std::string& flower) {
    planner::PdfaSpec s;
    s.propositions = {flower};
    s.states = {"before", "seen"};
    const std::vector<std::string> props = s.propositions;
    s.transitions = {{0, planner::Guard::parse(flower, props), 1, 0},
                     {0, planner::Guard::parse("!" + flower, props), 0, 0},
                     {1, planner::Guard::parse("true", props), 1, 0}};
    s.classNames = {"seen", "before"};
    s.classStates = {{1}, {0}};
    s.better = {{0, 1}};
    return planner::Pdfa(std::move(s));
}

/// Scenario YAML text, as if read from "fuzz/scenario.yaml" (relative preferences resolve against "fuzz/"). When it
/// is a small garden (at most 64 cells, battery at most 8), its garden MDP and its product with firstSightPdfa of
/// the first flower kind are built too, each within a 64 MiB limit.
inline void feedScenario(std::string_view input) {
    const sim::Scenario sc = sim::parseScenario(std::string(input), "fuzz/scenario.yaml");
    if (sc.width * sc.height > 64 || sc.battery > 8 || sc.flowers.empty()) return;
    constexpr std::uint64_t kLimit = std::uint64_t{64} << 20;
    const sim::GardenMdp garden(sc, kLimit);
    planner::ProductOptions options;
    options.maxBytes = kLimit;
    planner::buildProduct(garden.mdp(), firstSightPdfa(sc.flowers.front().name), options);
}

}  // namespace poplar::fuzz
