// Physics throughput of GardenWorld: one thread steps a world of B slots, each flying random garden rollouts
// (12 decision steps of random moves, the bird wandering its region, then a reset). Reports slot physics steps
// per second and the implied rollouts per second (12 x physicsStepsPerDecision() slot steps per rollout).
#include <benchmark/benchmark.h>

#include <string>
#include <vector>

#include "poplar/base/random.h"
#include "poplar/garden/move.h"
#include "poplar/garden/scenario.h"
#include "poplar/garden/world.h"

namespace {

using poplar::base::CounterRng;
using poplar::sim::Cell;
using poplar::sim::GardenWorld;
using poplar::sim::Move;

constexpr int kDecisionsPerRollout = 12;

// A uniformly random move of the (only) bird: stay or a 4-neighbour inside its region (the spec's bird).
Cell birdMove(const poplar::sim::Scenario& scenario, Cell bird, CounterRng& rng) {
    std::vector<Cell> options{bird};
    for (Move m : {Move::North, Move::South, Move::East, Move::West}) {
        const Cell c = poplar::sim::neighbour(bird, m);
        if (scenario.birds[0].roams(c)) options.push_back(c);
    }
    return options[rng.below(options.size())];
}

void stepWorld(benchmark::State& state) {
    const poplar::sim::Scenario scenario = poplar::sim::loadScenario(POPLAR_SOURCE_DIR "/scenarios/garden.yaml");
    const int slots = static_cast<int>(state.range(0));
    GardenWorld world(scenario, slots);
    const int perDecision = world.physicsStepsPerDecision();
    CounterRng rng(2024, static_cast<std::uint64_t>(slots));
    long long physicsStep = 0;
    for (auto _ : state) {
        if (physicsStep % perDecision == 0) {
            const bool newRollout = physicsStep % (perDecision * kDecisionsPerRollout) == 0;
            for (int s = 0; s < slots; ++s) {
                if (newRollout) world.resetSlot(s, scenario.beeStart, scenario.birdStarts());
                world.command(s, static_cast<Move>(rng.below(5)), {birdMove(scenario, world.birdCell(s, 0), rng)});
            }
        }
        world.step();
        ++physicsStep;
    }
    const double slotSteps = static_cast<double>(state.iterations()) * slots;
    state.SetItemsProcessed(static_cast<std::int64_t>(slotSteps));
    state.counters["per_slot_step"] =
        benchmark::Counter(slotSteps, benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
    state.counters["rollouts_per_s"] =
        benchmark::Counter(slotSteps / (perDecision * kDecisionsPerRollout), benchmark::Counter::kIsRate);
}

BENCHMARK(stepWorld)->ArgName("slots")->Arg(1)->Arg(16)->Arg(64)->Arg(256);

}  // namespace

BENCHMARK_MAIN();
