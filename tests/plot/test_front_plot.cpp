// The adapter from plan results to the scatter-plot matrix: which objectives are axes, names, series, highlight.

#include <catch2/catch.hpp>
#include <vector>

#include "poplar/base/errors.h"
#include "poplar/plot/front_plot.h"

using namespace poplar;

namespace {

/// The garden's objectives: Z1 = {p1}, Z2 = {p1, p2}, Z3 = {p1, p3}, Z4 = all classes.
planner::Objectives gardenObjectives() {
    planner::Objectives o;
    o.names = {"p1", "p2", "p3", "p4"};
    o.classes = {0b0001, 0b0011, 0b0101, 0b1111};
    return o;
}

planner::WeightedResult result(std::vector<double> weights, std::vector<double> value) {
    planner::WeightedResult r;
    r.weights = std::move(weights);
    r.value = std::move(value);
    return r;
}

}  // namespace

TEST_CASE("front plots name weak objectives after their classes' up-closures, the others by name", "[plot][front]") {
    const planner::Objectives o = gardenObjectives();
    CHECK(plot::objectiveAxisName(o, 0) == "P(p1)");
    CHECK(plot::objectiveAxisName(o, 1) == "P(p2 or better)");
    CHECK(plot::objectiveAxisName(o, 3) == "P(p4 or better)");
    planner::Objectives strong;
    strong.order = planner::StochasticOrder::strong;
    strong.names = {"up(p2)", "up{p2,p3}"};
    strong.classes = {0b0011, 0b0111};
    CHECK(plot::objectiveAxisName(strong, 0) == "P(up(p2))");
    CHECK(plot::objectiveAxisName(strong, 1) == "P(up{p2,p3})");
}

TEST_CASE("front plots show the free objectives with one mark per kind of policy", "[plot][front]") {
    const planner::Objectives o = gardenObjectives();
    planner::Front front;
    front.freeObjectives = {0, 1, 2};
    front.constantObjectives = {3};
    for (const auto& v : std::vector<std::vector<double>>{{0.5, 0.6, 0.9, 1}, {0.1, 0.9, 0.2, 1}}) {
        planner::FrontVertex vertex;
        vertex.value = v;
        front.vertices.push_back(vertex);
    }
    const std::vector<planner::WeightedResult> weighted{result({0.25, 0.25, 0.25, 0.25}, {0.5, 0.6, 0.9, 1})};
    const std::vector<planner::WeightedResult> random{result({0.7, 0.1, 0.1, 0.1}, {0.1, 0.9, 0.2, 1}),
                                                      result({0.1, 0.1, 0.7, 0.1}, {0.5, 0.6, 0.9, 1})};
    plot::FrontPlotInput in{&o, &front, &weighted, &random, 0, "garden"};
    const plot::ScatterMatrix chart = plot::frontScatterMatrix(in);
    CHECK(chart.axes == std::vector<std::string>{"P(p1)", "P(p2 or better)", "P(p3 or better)"});
    REQUIRE(chart.series.size() == 3);
    CHECK(chart.series[0].marker == plot::Marker::Disc);
    CHECK(chart.series[0].points == std::vector<std::vector<double>>{{0.5, 0.6, 0.9}, {0.1, 0.9, 0.2}});
    CHECK(chart.series[1].marker == plot::Marker::Cross);
    CHECK(chart.series[1].points.size() == 2);
    CHECK(chart.series[2].marker == plot::Marker::Square);
    REQUIRE(chart.highlight.has_value());
    CHECK(chart.highlight->point == std::vector<double>{0.5, 0.6, 0.9});
    CHECK(chart.highlight->label == "chosen [0.25, 0.25, 0.25, 0.25]");
    CHECK_FALSE(chart.series[0].connect);  // three axes: no polyline

    // Without a front the constant objective is found from the values: Z4 is 1 everywhere, the others vary.
    in.front = nullptr;
    CHECK(plot::plottedObjectives(in) == std::vector<std::size_t>{0, 1, 2});
    // Two free objectives: the vertices are joined.
    front.freeObjectives = {0, 1};
    in.front = &front;
    const plot::ScatterMatrix flat = plot::frontScatterMatrix(in);
    CHECK(flat.axes.size() == 2);
    CHECK(flat.series[0].connect);
}

TEST_CASE("front plots without anything to plot are input errors", "[plot][front]") {
    const planner::Objectives o = gardenObjectives();
    const std::vector<planner::WeightedResult> none;
    CHECK_THROWS_AS(plot::frontScatterMatrix({&o, nullptr, &none, &none, std::nullopt, ""}), base::InputError);
    // One policy whose values are all 0 or 1: every objective looks structurally constant.
    const std::vector<planner::WeightedResult> one{result({1, 0, 0, 0}, {0, 1, 0, 1})};
    CHECK_THROWS_AS(plot::frontScatterMatrix({&o, nullptr, &one, nullptr, std::nullopt, ""}), base::InputError);
    // A single policy with a fractional value keeps that objective.
    const std::vector<planner::WeightedResult> fractional{result({1, 0, 0, 0}, {0.3, 1, 0.3, 1})};
    CHECK(plot::plottedObjectives({&o, nullptr, &fractional, nullptr, std::nullopt, ""}) ==
          std::vector<std::size_t>{0, 2});
}
