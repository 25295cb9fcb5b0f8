#pragma once
// A garden scenario with the planner's objects built from it (abstract MDP, PDFA, product, objectives) and its
// equal-weight policy: the common setup of the rollout tests (tests/rollout, tests/garden) and the
// physics-semantics test (tests/garden). Executors keep references into it, so it is neither copied nor moved.

#include <string>
#include <vector>

#include "poplar/automata/pdfa.h"
#include "poplar/garden/garden_mdp.h"
#include "poplar/garden/scenario.h"
#include "poplar/io/preferences.h"
#include "poplar/product/orders.h"
#include "poplar/product/product.h"
#include "poplar/solve/solver.h"

namespace poplar::test {

/// A scenario file of the repository, e.g. "scenarios/garden.yaml".
inline sim::Scenario repositoryScenario(const std::string& relative) {
    return sim::loadScenario(std::string(POPLAR_SOURCE_DIR) + "/" + relative);
}

struct PlannedGarden {
    sim::Scenario scenario;
    sim::GardenMdp garden;
    planner::Pdfa pdfa;
    planner::Product product;
    planner::Objectives objectives;
    planner::WeightedSolver solver;
    planner::WeightedResult equalWeights;

    explicit PlannedGarden(sim::Scenario s)
        : scenario(std::move(s)),
          garden(scenario),
          pdfa(planner::loadPreferences(scenario.preferences)),
          product(planner::buildProduct(garden.mdp(), pdfa)),
          objectives(planner::makeObjectives(pdfa)),
          solver(product, objectives),
          equalWeights(solver.solve(std::vector<double>(pdfa.numClasses(), 1.0 / pdfa.numClasses()))) {}
    PlannedGarden(const PlannedGarden&) = delete;
    PlannedGarden& operator=(const PlannedGarden&) = delete;

    /// The deterministic and the stochastic garden of the paper, built once per test program.
    static const PlannedGarden& deterministic() {
        static const PlannedGarden g(repositoryScenario("scenarios/garden.yaml"));
        return g;
    }
    static const PlannedGarden& stochastic() {
        static const PlannedGarden g(repositoryScenario("scenarios/garden-stochastic.yaml"));
        return g;
    }
};

}  // namespace poplar::test
