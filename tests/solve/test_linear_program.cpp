// The GLPK wrapper on linear programs solved by hand.

#include <catch2/catch.hpp>

#include "poplar/solve/linear_program.h"

using poplar::planner::LinearProgram;
using Bound = LinearProgram::Bound;

TEST_CASE("LinearProgram: a two-variable maximum by hand, plain and scaled", "[lp]") {
    // max x + y subject to x + 2y <= 4 and 3x + y <= 6, x, y >= 0: the corner x = 8/5, y = 6/5.
    for (bool scaled : {false, true}) {
        LinearProgram lp(2);
        lp.setObjective(0, 1);
        lp.setObjective(1, 1);
        lp.addRow({1, 2}, Bound::kUpper, 0, 4);
        lp.addRow({3, 1}, Bound::kUpper, 0, 6);
        REQUIRE((scaled ? lp.solveScaled() : lp.solve()));
        CHECK(lp.value(0) == Approx(1.6).margin(1e-12));
        CHECK(lp.value(1) == Approx(1.2).margin(1e-12));
    }
}

TEST_CASE("LinearProgram: column bounds, equality rows and infeasibility", "[lp]") {
    // max t subject to t <= w1 - w2, w1 + w2 = 1, w1 in [0, 0.25] and w2 fixed at 0.5: w1 + w2 = 1 cannot hold
    // with w1 <= 0.25, so the program is infeasible.
    LinearProgram infeasible(3);
    infeasible.setColumnBounds(0, Bound::kDouble, 0, 0.25);
    infeasible.setColumnBounds(1, Bound::kFixed, 0.5, 0.5);
    infeasible.setColumnBounds(2, Bound::kFree, 0);
    infeasible.setObjective(2, 1);
    infeasible.addRow({1, -1, -1}, Bound::kLower, 0);
    infeasible.addRow({1, 1, 0}, Bound::kFixed, 1, 1);
    CHECK(!infeasible.solve());

    // With w2 fixed at 0.75 instead: w1 = 0.25 and t = w1 - w2 = -0.5, a negative free column.
    LinearProgram lp(3);
    lp.setColumnBounds(0, Bound::kDouble, 0, 0.25);
    lp.setColumnBounds(1, Bound::kFixed, 0.75, 0.75);
    lp.setColumnBounds(2, Bound::kFree, 0);
    lp.setObjective(2, 1);
    lp.addRow({1, -1, -1}, Bound::kLower, 0);
    lp.addRow({1, 1, 0}, Bound::kFixed, 1, 1);
    REQUIRE(lp.solve());
    CHECK(lp.value(0) == Approx(0.25).margin(1e-12));
    CHECK(lp.value(2) == Approx(-0.5).margin(1e-12));
}
