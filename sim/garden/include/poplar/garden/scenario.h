#pragma once
/// \file
/// A garden scenario as read from its YAML file: the constant description shared by the planner's abstract
/// model and the Box2D simulator. Plain data; loadScenario validates it.

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "poplar/product/stochastic_order.h"

namespace poplar::sim {

/// A grid cell: x eastward from 0, y northward from 0; (0, 0) is the south-west corner.
struct Cell {
    int x = 0;
    int y = 0;
    friend bool operator==(const Cell&, const Cell&) = default;
};

/// One kind of flower: an atomic proposition true on any of its cells.
struct FlowerKind {
    std::string name;
    std::vector<Cell> cells;
};

/// A bird: it starts in `start` and roams `region`, each step staying or moving to a 4-neighbour in the region.
struct Bird {
    Cell start;
    std::vector<Cell> region;
    bool roams(Cell c) const;
};

/// At most this many birds (each one multiplies the abstract states by its region's size).
inline constexpr std::size_t kMaxBirds = 8;

/// Deliberate model mismatch for validation studies: a force field on the bee.
struct WindConfig {
    bool enabled = false;
    double directionDeg = 0;     ///< direction the wind blows towards, degrees counter-clockwise from east
    double strength = 0;         ///< force in newtons
    double gustProbability = 0;  ///< per decision step, chance of a gust
    double gustStrength = 0;     ///< extra force during a gust, newtons
};

/// The `sim:` section: parameters of the Box2D simulator only (the planner ignores them).
struct SimConfig {
    double cellSize = 1.0;           ///< metres per cell
    double stepSeconds = 1.0;        ///< simulated time of one decision step
    int physicsHz = 30;              ///< physics steps per simulated second
    std::optional<double> intended;  ///< simulator-only actuation probability (mismatch), overrides bee.intended
    WindConfig wind;
};

struct Scenario {
    std::string name;
    std::string sourceFile;  ///< path the scenario was read from ("" when built in code)
    int gardenLine = 0;      ///< line of its `garden:` section, for messages about the model's size (0: unknown)
    int width = 5;
    int height = 4;
    std::vector<FlowerKind> flowers;  ///< in file order; each kind is a proposition
    std::vector<Cell> obstacles;      ///< cells the bee cannot enter (a move into one leaves it where it is)
    std::vector<Cell> chargers;       ///< cells where the bee can charge (C sets the battery to `battery`)
    Cell beeStart;
    int battery = 12;
    double intended = 1.0;          ///< probability of the intended move
    double failure = 0.0;           ///< chance that a step other than stop ends the run instead (s_bot)
    std::vector<Bird> birds;        ///< in file order (the `bird:` key is one bird)
    std::vector<double> rainStart;  ///< start[k]: chance rain starts after k dry steps
    std::vector<double> rainStop;   ///< stop[j]: chance rain stops after j rainy steps
    std::string preferences;        ///< PDFA file, resolved against the scenario's folder
    /// The stochastic order the tools plan for unless told otherwise (`order:`; none means weak).
    std::optional<planner::StochasticOrder> order;
    SimConfig sim;

    /// The simulator's actuation probability: sim.intended when set, else intended.
    double simIntended() const { return sim.intended.value_or(intended); }
    /// Flower kind index at cell c, or -1 (at most one kind per cell).
    int flowerAt(Cell c) const;
    /// Whether c lies in some bird's region.
    bool inBirdRegion(Cell c) const;
    /// The birds' start cells, in order.
    std::vector<Cell> birdStarts() const;
    bool isObstacle(Cell c) const;
    bool isCharger(Cell c) const;
    /// Whether the bee can be in cell c: inside the grid and not an obstacle.
    bool isOpen(Cell c) const;
};

/// Reads and validates a scenario file (format: docs/scenario-format.md). Throws InputError naming the file, line
/// and key of any problem; unknown keys are errors. `preferences` is resolved against the file's folder.
Scenario loadScenario(const std::string& path);

/// Parses and validates scenario YAML text as if read from the file `sourceName` (used in messages, as
/// Scenario::sourceFile and as the base of relative `preferences` paths). For tests and fuzzing.
Scenario parseScenario(const std::string& yamlText, const std::string& sourceName);

}  // namespace poplar::sim
