#include <algorithm>
#include <bit>
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <vector>

#include "poplar/base/errors.h"
#include "poplar/base/random.h"
#include "poplar/garden/move.h"
#include "poplar/garden/snapshot.h"
#include "poplar/garden/wind.h"
#include "poplar/garden/world.h"

using poplar::base::CounterRng;
using poplar::planner::Label;
using poplar::sim::Cell;
using poplar::sim::FlightParams;
using poplar::sim::GardenWorld;
using poplar::sim::Move;
using poplar::sim::Scenario;
using poplar::sim::Vec2;

namespace {

// The spec's garden, built in code: tulip (bit 0) at (4, 3), orchid (bit 1) at (1, 1), daisy (bit 2) at (0, 2).
Scenario garden(double cellSize = 1.0, double stepSeconds = 1.0, int physicsHz = 30) {
    Scenario s;
    s.name = "garden";
    s.width = 5;
    s.height = 4;
    s.flowers = {{"tulip", {{4, 3}}}, {"orchid", {{1, 1}}}, {"daisy", {{0, 2}}}};
    s.beeStart = {0, 0};
    s.birds = {{{3, 1}, {{2, 0}, {3, 0}, {4, 0}, {2, 1}, {3, 1}, {4, 1}}}};
    s.sim.cellSize = cellSize;
    s.sim.stepSeconds = stepSeconds;
    s.sim.physicsHz = physicsHz;
    return s;
}

// The garden with a hedge: an L of obstacles (1, 2), (2, 2), (3, 2), (2, 3) whose boxes meet along edges, so a bee
// can touch two boxes at once at a joint or in a concave corner.
Scenario hedged() {
    Scenario s = garden();
    s.obstacles = {{1, 2}, {2, 2}, {3, 2}, {2, 3}};
    return s;
}

// How many walls and obstacle boxes lie within `reach` metres of the point p.
int blockedNear(const Scenario& s, Vec2 p, double reach) {
    const double size = s.sim.cellSize;
    int near = 0;
    for (double d : {p.x, p.y, s.width * size - p.x, s.height * size - p.y}) near += d < reach ? 1 : 0;
    for (const Cell& c : s.obstacles) {
        const double dx = std::max({c.x * size - p.x, 0.0, p.x - (c.x + 1) * size});
        const double dy = std::max({c.y * size - p.y, 0.0, p.y - (c.y + 1) * size});
        near += std::hypot(dx, dy) < reach ? 1 : 0;
    }
    return near;
}

// Distance from p to the nearest wall or obstacle box (0 inside a box).
double clearance(const Scenario& s, Vec2 p) {
    const double size = s.sim.cellSize;
    double best = std::min({p.x, p.y, s.width * size - p.x, s.height * size - p.y});
    for (const Cell& c : s.obstacles) {
        const double dx = std::max({c.x * size - p.x, 0.0, p.x - (c.x + 1) * size});
        const double dy = std::max({c.y * size - p.y, 0.0, p.y - (c.y + 1) * size});
        best = std::min(best, std::hypot(dx, dy));
    }
    return best;
}

Vec2 centreOf(const Scenario& s, Cell c) { return {(c.x + 0.5) * s.sim.cellSize, (c.y + 0.5) * s.sim.cellSize}; }

Move randomMove(CounterRng& rng) { return static_cast<Move>(rng.below(5)); }

// Stay or a 4-neighbour inside the bird's region, uniformly.
Cell randomBirdTarget(const Scenario& s, Cell bird, CounterRng& rng) {
    std::vector<Cell> options{bird};
    for (Move m : {Move::North, Move::South, Move::East, Move::West}) {
        const Cell c = poplar::sim::neighbour(bird, m);
        if (s.birds[0].roams(c)) options.push_back(c);
    }
    return options[rng.below(options.size())];
}

bool sameBits(double a, double b) { return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b); }
bool sameBits(Vec2 a, Vec2 b) { return sameBits(a.x, b.x) && sameBits(a.y, b.y); }

// One slot's commands for a whole rollout (12 decision steps) and the trajectory they produce.
struct Commands {
    std::vector<Move> moves;
    std::vector<Cell> birdTargets;
    std::vector<Vec2> winds;
};

Commands randomCommands(const Scenario& s, Cell bird, CounterRng& rng, double windStrength) {
    Commands c;
    for (int d = 0; d < 12; ++d) {
        c.moves.push_back(randomMove(rng));
        bird = randomBirdTarget(s, bird, rng);
        c.birdTargets.push_back(bird);
        const double angle = 2 * std::numbers::pi * rng.uniform();
        c.winds.push_back({windStrength * std::cos(angle), windStrength * std::sin(angle)});
    }
    return c;
}

// Per physics step: bee position, bee velocity, bird position.
struct Sample {
    Vec2 bee, beeVelocity, bird;
};

}  // namespace

TEST_CASE("the bee reaches each commanded centre and flies blocked moves into the wall and back", "[world]") {
    const auto [cellSize, stepSeconds, physicsHz, withHedge] =
        GENERATE(table<double, double, int, bool>({{1.0, 1.0, 30, false},
                                                   {2.0, 0.5, 60, false},
                                                   {0.5, 1.0, 20, false},
                                                   {1.0, 1.0, 30, true},
                                                   {0.5, 1.0, 20, true}}));
    CAPTURE(cellSize, stepSeconds, physicsHz, withHedge);
    Scenario s = garden(cellSize, stepSeconds, physicsHz);
    if (withHedge) s.obstacles = hedged().obstacles;
    std::vector<Cell> open;
    for (int y = 0; y < s.height; ++y)
        for (int x = 0; x < s.width; ++x)
            if (s.isOpen({x, y})) open.push_back({x, y});
    const int perCell = 3, slots = static_cast<int>(open.size()) * perCell;
    GardenWorld world(s, slots);
    REQUIRE(world.physicsStepsPerDecision() == static_cast<int>(std::lround(stepSeconds * physicsHz)));

    CounterRng rng(11, 0);
    std::vector<Cell> bee(slots), bird(slots);
    for (int i = 0; i < slots; ++i) {
        bee[i] = open[static_cast<std::size_t>(i) % open.size()];  // every open cell, perCell times
        bird[i] = s.birds[0].region[rng.below(s.birds[0].region.size())];
        world.resetSlot(i, bee[i], {bird[i]});
    }
    const double radius = FlightParams{}.beeRadius * cellSize;
    double worstMove = 0, worstBump = 0, worstBird = 0, closestToWall = 1e9;
    int bumps = 0, moves = 0, bumpsWithoutContact = 0, movesWithContact = 0, wrongCells = 0;
    for (int decision = 0; decision < 12; ++decision) {
        std::vector<bool> blocked(slots);
        std::vector<int> contactsBefore(slots);
        for (int i = 0; i < slots; ++i) {
            const Move move = randomMove(rng);
            const Cell to = poplar::sim::neighbour(bee[i], move);
            blocked[i] = !s.isOpen(to);
            if (!blocked[i]) bee[i] = to;
            bird[i] = randomBirdTarget(s, bird[i], rng);
            contactsBefore[i] = world.wallContacts(i);
            world.command(i, move, {bird[i]});
        }
        for (int k = 0; k < world.physicsStepsPerDecision(); ++k) {
            world.step();
            for (int i = 0; i < slots; ++i) closestToWall = std::min(closestToWall, clearance(s, world.pose(i).bee));
        }
        for (int i = 0; i < slots; ++i) {
            const double error = (world.pose(i).bee - centreOf(s, bee[i])).norm() / cellSize;
            const bool touched = world.wallContacts(i) > contactsBefore[i];
            if (blocked[i]) {
                ++bumps;
                worstBump = std::max(worstBump, error);
                bumpsWithoutContact += touched ? 0 : 1;
            } else {
                ++moves;
                worstMove = std::max(worstMove, error);
                movesWithContact += touched ? 1 : 0;
            }
            wrongCells += world.beeCell(i) == bee[i] ? 0 : 1;
            worstBird = std::max(worstBird, (world.pose(i).birds[0] - centreOf(s, bird[i])).norm() / cellSize);
        }
    }
    CAPTURE(worstMove, worstBump, worstBird, closestToWall, bumps, moves);
    CHECK(bumps > 100);  // random moves from border cells often leave the grid
    CHECK(moves > 400);
    CHECK(worstMove <= 0.05);
    CHECK(worstBump <= 0.05);
    CHECK(bumpsWithoutContact == 0);  // every blocked move really met the wall or the obstacle
    CHECK(movesWithContact == 0);     // flying between centres never touches a wall or an obstacle
    CHECK(wrongCells == 0);
    CHECK(worstBird <= 1e-4);
    // Never outside the garden or in an obstacle; the bee's circle overlaps them by less than half its radius.
    CHECK(closestToWall >= radius / 2);
}

TEST_CASE("a slot's trajectory is bit-identical alone and among 63 other slots", "[world]") {
    // 30 N > the 20 N thrust limit: bees are pinned into walls and corners, and with the hedge against joints
    // between obstacle boxes and into their corners.
    const auto [windStrength, withHedge] =
        GENERATE(table<double, bool>({{0.0, false}, {30.0, false}, {0.0, true}, {30.0, true}}));
    CAPTURE(windStrength, withHedge);
    const Scenario s = withHedge ? hedged() : garden();
    CounterRng rng(5, 1);
    const Commands mine = randomCommands(s, s.birds[0].start, rng, windStrength);
    const Cell start{2, 1};

    GardenWorld alone(s, 1);
    GardenWorld crowd(s, 64);
    constexpr int kMine = 5;
    alone.resetSlot(0, start, s.birdStarts());
    std::vector<Commands> others(64);
    for (int i = 0; i < 64; ++i) {
        others[i] = randomCommands(s, s.birds[0].start, rng, windStrength);
        const Cell other{i % 5, i % 4};
        crowd.resetSlot(i, i == kMine ? start : s.isOpen(other) ? other : s.beeStart, s.birdStarts());
    }
    const double touching = FlightParams{}.beeRadius + 0.011;  // radius + Box2D's polygon skin (0.01 m) + slack
    int mismatches = 0, contacts = 0, cornered = 0;
    for (int d = 0; d < 12; ++d) {
        alone.command(0, mine.moves[d], {mine.birdTargets[d]}, mine.winds[d]);
        for (int i = 0; i < 64; ++i) {
            const Commands& c = i == kMine ? mine : others[i];
            crowd.command(i, c.moves[d], {c.birdTargets[d]}, c.winds[d]);
        }
        for (int k = 0; k < alone.physicsStepsPerDecision(); ++k) {
            alone.step();
            crowd.step();
            const auto a = alone.pose(0), b = crowd.pose(kMine);
            // Positions bit for bit; velocities by value (a zero's sign is not part of the claim).
            const bool same = sameBits(a.bee, b.bee) && sameBits(a.birds[0], b.birds[0]) &&
                              a.beeVelocity.x == b.beeVelocity.x && a.beeVelocity.y == b.beeVelocity.y;
            mismatches += same ? 0 : 1;
            for (int i = 0; i < 64; ++i)  // bees pressed into a corner or a joint: two contacts at once
                cornered += blockedNear(s, crowd.pose(i).bee, touching) >= 2 ? 1 : 0;
        }
    }
    for (int i = 0; i < 64; ++i) contacts += crowd.wallContacts(i);
    CHECK(mismatches == 0);
    CHECK(alone.wallContacts(0) == crowd.wallContacts(kMine));
    CHECK(contacts > 20);  // the crowd did meet walls meanwhile
    if (windStrength > 0) CHECK(cornered > 100);
}

TEST_CASE("a bee pressed along a hedge slides over the joints of its boxes without catching on them", "[world]") {
    // A 49 N wind south-east, beyond the thrust limit, presses a hovering bee onto the top faces of the hedge
    // (1, 2), (2, 2), (3, 2) and drives it east along them. Where two boxes meet, the corner of the box behind
    // is no obstacle: the bee must neither slow down nor be kicked up there.
    Scenario s = garden();
    s.obstacles = {{1, 2}, {2, 2}, {3, 2}};
    GardenWorld world(s, 1);
    world.resetSlot(0, {1, 3}, s.birdStarts());
    bool resting = false;
    int samples = 0, kicks = 0, slowdowns = 0;
    double speed = 0;
    for (int d = 0; d < 4; ++d) {
        world.command(0, Move::Stay, s.birdStarts(), {28, -40});
        for (int k = 0; k < world.physicsStepsPerDecision(); ++k) {
            world.step();
            const auto p = world.pose(0);
            resting |= p.beeVelocity.y == 0 && p.bee.y < 3.2;  // landed on the hedge
            if (!resting || p.bee.x > 3.9) continue;
            ++samples;
            kicks += p.beeVelocity.y > 0 ? 1 : 0;
            slowdowns += p.beeVelocity.x < speed ? 1 : 0;
            speed = p.beeVelocity.x;
        }
    }
    CHECK(samples > 10);  // over both joints, at x = 2 and x = 3
    CHECK(kicks == 0);
    CHECK(slowdowns == 0);
}

TEST_CASE("replaying a command sequence after a reset is bit-identical", "[world]") {
    const Scenario s = garden();
    CounterRng rng(8, 2);
    const Commands commands = randomCommands(s, s.birds[0].start, rng, 12.0);
    GardenWorld world(s, 4);
    GardenWorld fresh(s, 1);
    const auto run = [&](GardenWorld& w, int slot) {
        w.resetSlot(slot, s.beeStart, s.birdStarts());
        std::vector<Sample> trace;
        for (int d = 0; d < 12; ++d) {
            w.command(slot, commands.moves[d], {commands.birdTargets[d]}, commands.winds[d]);
            for (int k = 0; k < w.physicsStepsPerDecision(); ++k) {
                w.step();
                const auto p = w.pose(slot);
                trace.push_back({p.bee, p.beeVelocity, p.birds[0]});
            }
        }
        return trace;
    };
    const std::vector<Sample> first = run(world, 2);
    // Disturb the world's state (other slots and the same slot) before the replay.
    for (int i = 0; i < 4; ++i) world.command(i, Move::East, {{4, 0}}, {25, 25});
    for (int k = 0; k < 45; ++k) world.step();
    const std::vector<Sample> again = run(world, 2), elsewhere = run(fresh, 0);
    REQUIRE(first.size() == again.size());
    int differences = 0;
    for (std::size_t k = 0; k < first.size(); ++k) {
        for (const auto* other : {&again, &elsewhere}) {
            const Sample& b = (*other)[k];
            differences += sameBits(first[k].bee, b.bee) && sameBits(first[k].bird, b.bird) &&
                                   first[k].beeVelocity == b.beeVelocity
                               ? 0
                               : 1;
        }
    }
    CHECK(differences == 0);
    CHECK(world.wallContacts(2) == fresh.wallContacts(0));
}

TEST_CASE("flowersAt holds exactly the flower of the sensor square under the bee's centre", "[world]") {
    Scenario s = garden();
    s.flowers[0].cells.push_back({2, 3});  // a second tulip cell
    GardenWorld world(s, 1);
    const auto expected = [](Cell c) -> Label {
        if ((c.x == 4 && c.y == 3) || (c.x == 2 && c.y == 3)) return 1;  // tulip
        if (c.x == 1 && c.y == 1) return 2;                              // orchid
        if (c.x == 0 && c.y == 2) return 4;                              // daisy
        return 0;
    };
    int flowerCells = 0;
    for (int x = 0; x < s.width; ++x) {
        for (int y = 0; y < s.height; ++y) {
            const Cell c{x, y};
            CAPTURE(x, y);
            world.resetSlot(0, c, {{3, 1}});
            CHECK(world.flowersAt(0) == expected(c));
            flowerCells += expected(c) != 0 ? 1 : 0;
            // Just inside the cell's corners, the sensor of the cell answers alone.
            for (double dx : {0.01, 0.99}) {
                for (double dy : {0.01, 0.99}) CHECK(world.flowersAt(Vec2{x + dx, y + dy}) == expected(c));
            }
        }
    }
    CHECK(flowerCells == 4);
    CHECK(world.flowersAt(Vec2{-0.5, 2.5}) == 0);  // outside the garden, west of the daisy

    // Flying onto the daisy: no label before, the daisy's after.
    world.resetSlot(0, {0, 1}, {{3, 1}});
    CHECK(world.flowersAt(0) == 0);
    world.command(0, Move::North, {{3, 1}});
    for (int k = 0; k < world.physicsStepsPerDecision(); ++k) world.step();
    CHECK(world.flowersAt(0) == 4);
}

TEST_CASE("a hovering bee holds its cell up to half the thrust limit of wind and is blown off at twice it", "[world]") {
    const Scenario s = garden();
    GardenWorld world(s, s.width * s.height);
    const double limit = world.controller().thrustLimit();
    REQUIRE(limit == Approx(20.0));  // 1 kg x 20 cells per step^2 x 1 m / (1 s)^2

    for (const double strength : {0.0, 0.5 * limit, 2.0 * limit}) {
        CAPTURE(strength);
        for (int i = 0; i < world.slots(); ++i) {
            world.resetSlot(i, {i % s.width, i / s.width}, s.birdStarts());
            world.command(i, Move::Stay, s.birdStarts(), {strength, 0});  // eastwards
        }
        for (int k = 0; k < world.physicsStepsPerDecision(); ++k) world.step();
        for (int i = 0; i < world.slots(); ++i) {
            const Cell start{i % s.width, i / s.width};
            const Cell reached = world.beeCell(i);
            CAPTURE(start.x, start.y, reached.x, reached.y);
            if (strength < limit || start.x == s.width - 1) {
                CHECK(reached == start);  // held (or pinned against the east wall)
            } else {
                CHECK(reached.x > start.x);  // blown east
                CHECK(reached.y == start.y);
            }
        }
    }
}

TEST_CASE("a wind below half the thrust limit never changes the reached cell of random flights", "[world]") {
    const Scenario s = garden();
    GardenWorld world(s, 40);
    const double strength = 0.5 * world.controller().thrustLimit();
    CounterRng rng(3, 4);
    std::vector<Cell> bee(40);
    for (int i = 0; i < 40; ++i) {
        bee[i] = {i % s.width, (i / s.width) % s.height};
        world.resetSlot(i, bee[i], s.birdStarts());
    }
    int wrong = 0;
    for (int d = 0; d < 12; ++d) {
        for (int i = 0; i < 40; ++i) {
            const Move move = randomMove(rng);
            const Cell to = poplar::sim::neighbour(bee[i], move);
            if (s.isOpen(to)) bee[i] = to;
            const double angle = 2 * std::numbers::pi * rng.uniform();
            world.command(i, move, s.birdStarts(), {strength * std::cos(angle), strength * std::sin(angle)});
        }
        for (int k = 0; k < world.physicsStepsPerDecision(); ++k) world.step();
        for (int i = 0; i < 40; ++i) wrong += world.beeCell(i) == bee[i] ? 0 : 1;
    }
    CHECK(wrong == 0);
}

TEST_CASE("WindField draws one number per step when enabled and adds gusts at their rate", "[world]") {
    poplar::sim::WindConfig config;
    config.directionDeg = 90;  // northwards
    config.strength = 3;
    config.gustProbability = 0.25;
    config.gustStrength = 4;

    CounterRng rng(1, 9), untouched(1, 9);
    CHECK(poplar::sim::WindField(config).sample(rng) == Vec2{});  // disabled: zero, and no draw
    CHECK(rng.next() == untouched.next());

    config.enabled = true;
    const poplar::sim::WindField wind(config);
    constexpr int kDraws = 20000;
    int gusts = 0;
    for (int i = 0; i < kDraws; ++i) {
        const Vec2 f = wind.sample(rng);
        REQUIRE(std::abs(f.x) < 1e-12);
        REQUIRE((f.y == Approx(3) || f.y == Approx(7)));
        gusts += f.y > 5 ? 1 : 0;
    }
    const double sigma = std::sqrt(kDraws * 0.25 * 0.75);
    CHECK(std::abs(gusts - kDraws * 0.25) < 4 * sigma);

    // Exactly one draw per sample: the gust decision of draw i is uniform number i of the stream.
    CounterRng a(2, 3), b(2, 3);
    for (int i = 0; i < 100; ++i) CHECK((wind.sample(a).y > 5) == (b.uniform() < 0.25));
}

TEST_CASE("snapshots carry the slot's geometry", "[world]") {
    const Scenario s = garden(2.0, 0.5, 60);
    GardenWorld world(s, 2);
    world.resetSlot(1, {1, 2}, {{4, 0}});
    world.command(1, Move::East, {{4, 1}});
    for (int k = 0; k < 7; ++k) world.step();
    poplar::sim::Snapshot snap;
    world.fillSnapshot(1, snap);
    const auto pose = world.pose(1);
    CHECK(snap.bee == pose.bee);
    CHECK(snap.beeVelocity == pose.beeVelocity);
    CHECK(snap.birds == pose.birds);
    CHECK(snap.bee.x > 3.0);  // under way from x = 3 m to x = 5 m
    CHECK(snap.cellSize == 2.0);
    CHECK(snap.width == 5);
    CHECK(snap.height == 4);
    CHECK(snap.beeRadius == Approx(0.3));
    CHECK(snap.birdRadius == Approx(0.5));
    CHECK(snap.time == Approx(7.0 / 60));
    CHECK(world.centre({1, 2}) == Vec2{3.0, 5.0});
    CHECK(world.cellOf({-0.1, 8.5}) == Cell{0, 3});   // clamped
    CHECK(world.cellOf({4.0, 3.999}) == Cell{2, 1});  // floor
}

TEST_CASE("several birds each glide to their own targets, and a garden may have none", "[world]") {
    Scenario s = garden();
    s.birds.push_back({{1, 2}, {{1, 2}, {2, 2}, {1, 3}}});
    GardenWorld world(s, 3);
    REQUIRE(world.birds() == 2);
    const std::vector<std::vector<Cell>> targets{{{2, 1}, {2, 2}}, {{3, 0}, {1, 3}}, {{3, 1}, {1, 2}}};
    for (int i = 0; i < 3; ++i) {
        world.resetSlot(i, s.beeStart, s.birdStarts());
        world.command(i, Move::East, targets[std::size_t(i)]);
    }
    for (int k = 0; k < world.physicsStepsPerDecision(); ++k) world.step();
    for (int i = 0; i < 3; ++i)
        for (std::size_t b = 0; b < 2; ++b) {
            CAPTURE(i, b);
            CHECK(world.birdCell(i, b) == targets[std::size_t(i)][b]);
            CHECK((world.pose(i).birds[b] - centreOf(s, targets[std::size_t(i)][b])).norm() < 1e-4);
        }
    poplar::sim::Snapshot snap;
    world.fillSnapshot(2, snap);
    CHECK(snap.birds.size() == 2);

    s.birds.clear();
    GardenWorld empty(s, 1);
    CHECK(empty.birds() == 0);
    empty.command(0, Move::North, {});
    for (int k = 0; k < empty.physicsStepsPerDecision(); ++k) empty.step();
    CHECK(empty.beeCell(0) == Cell{0, 1});
    CHECK(empty.pose(0).birds.empty());
}

TEST_CASE("a decision step must be a whole number of physics steps", "[world]") {
    Scenario s = garden(1.0, 0.35, 30);  // 10.5 physics steps
    s.sourceFile = "garden.yaml";
    CHECK_THROWS_WITH(GardenWorld(s, 1), Catch::Contains("garden.yaml") && Catch::Contains("sim.physics_hz"));
    s.sim.stepSeconds = 0.5;
    CHECK(GardenWorld(s, 1).physicsStepsPerDecision() == 15);
}
