#include "poplar/plot/front_plot.h"

#include <bit>
#include <cmath>
#include <cstdio>

#include "poplar/base/errors.h"

namespace poplar::plot {

namespace {

constexpr double kTolerance = 1e-9;

/// Every value vector the chart shows.
std::vector<const std::vector<double>*> allValues(const FrontPlotInput& in) {
    std::vector<const std::vector<double>*> out;
    if (in.front)
        for (const auto& v : in.front->vertices) out.push_back(&v.value);
    for (const auto* results : {in.weighted, in.random})
        if (results)
            for (const auto& r : *results) out.push_back(&r.value);
    return out;
}

std::vector<double> project(const std::vector<double>& value, const std::vector<std::size_t>& dims) {
    std::vector<double> out;
    for (std::size_t d : dims) out.push_back(value[d]);
    return out;
}

}  // namespace

std::string objectiveAxisName(const planner::Objectives& objectives, std::size_t i) {
    const std::string& name = objectives.names[i];
    // Weak objectives are named after their class; the other orders' names spell out their sets.
    const bool orBetter =
        objectives.order == planner::StochasticOrder::weak && std::popcount(objectives.classes[i]) > 1;
    return orBetter ? "P(" + name + " or better)" : "P(" + name + ")";
}

std::vector<std::size_t> plottedObjectives(const FrontPlotInput& in) {
    POPLAR_ASSERT(in.objectives != nullptr, "a front plot needs the objectives");
    if (in.front) return in.front->freeObjectives;
    const auto values = allValues(in);
    std::vector<std::size_t> dims;
    for (std::size_t i = 0; i < in.objectives->size(); ++i) {
        bool varies = false;
        for (const auto* v : values) varies = varies || std::abs((*v)[i] - (*values.front())[i]) > kTolerance;
        const double first = values.empty() ? 0 : (*values.front())[i];
        const bool zeroOrOne = std::abs(first) <= kTolerance || std::abs(first - 1) <= kTolerance;
        if (!values.empty() && (varies || !zeroOrOne)) dims.push_back(i);
    }
    return dims;
}

ScatterMatrix frontScatterMatrix(const FrontPlotInput& in) {
    POPLAR_ASSERT(in.objectives != nullptr, "a front plot needs the objectives");
    const base::SourceLocation where{"", 0, "--plot"};
    if (allValues(in).empty()) throw base::InputError(where, "no policy to plot (give --front, --random or --weights)");
    const std::vector<std::size_t> dims = plottedObjectives(in);
    if (dims.empty()) throw base::InputError(where, "every objective is constant: the front is a single point");

    ScatterMatrix chart;
    chart.title = in.title;
    for (std::size_t d : dims) chart.axes.push_back(objectiveAxisName(*in.objectives, d));
    const bool line = dims.size() == 2;
    // Two axes: one square panel and the legend beside it; more: a square matrix.
    chart.width = dims.size() <= 2 ? 1000 : 900;
    chart.height = dims.size() == 1 ? 340 : dims.size() == 2 ? 660 : 900;
    if (in.front) {
        Series s{"exact front vertex (" + std::to_string(in.front->vertices.size()) + ")",
                 {},
                 Marker::Disc,
                 {31, 119, 180},
                 line};
        for (const auto& v : in.front->vertices) s.points.push_back(project(v.value, dims));
        chart.series.push_back(std::move(s));
    }
    if (in.random && !in.random->empty()) {
        Series s{"random-weight policy (" + std::to_string(in.random->size()) + ")",
                 {},
                 Marker::Cross,
                 {255, 127, 14},
                 false};
        for (const auto& r : *in.random) s.points.push_back(project(r.value, dims));
        chart.series.push_back(std::move(s));
    }
    if (in.weighted && !in.weighted->empty()) {
        Series s{"given-weight policy (" + std::to_string(in.weighted->size()) + ")",
                 {},
                 Marker::Square,
                 {44, 160, 44},
                 false};
        for (const auto& r : *in.weighted) s.points.push_back(project(r.value, dims));
        chart.series.push_back(std::move(s));
    }
    if (in.highlightWeighted) {
        POPLAR_ASSERT(in.weighted && *in.highlightWeighted < in.weighted->size(), "highlight index out of range");
        const auto& chosen = (*in.weighted)[*in.highlightWeighted];
        std::string label = "chosen [";
        char buf[16];
        for (std::size_t i = 0; i < chosen.weights.size(); ++i) {
            std::snprintf(buf, sizeof buf, "%s%.2f", i ? ", " : "", chosen.weights[i]);
            label += buf;
        }
        chart.highlight = Highlight{project(chosen.value, dims), label + "]", {214, 39, 40}};
    }
    return chart;
}

}  // namespace poplar::plot
