#include "poplar/validation/validation.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "number_text.h"
#include "poplar/base/random.h"
#include "poplar/stats/checks.h"
#include "poplar/stats/multiple_testing.h"

namespace poplar::eval {
namespace {

constexpr double kRounding = 1e-12;  // tolerance of a prediction's coverage by an interval

// Keeps the rollout with the lower (seed, index).
void keepFirst(std::optional<RolloutId>& first, const RolloutId& id) {
    if (!first || id < *first) first = id;
}

std::string describe(const RolloutId& id) {
    return "rollout " + std::to_string(id.index) + " of seed " + std::to_string(id.seed);
}

Interval intervalFor(std::uint64_t k, std::uint64_t n, const ValidationOptions& options) {
    return options.interval == IntervalMethod::Wilson ? wilsonInterval(k, n, options.level)
                                                      : clopperPearsonInterval(k, n, options.level);
}

ProportionCheck proportion(std::string name, double predicted, std::uint64_t count, std::uint64_t n,
                           const ValidationOptions& options) {
    ProportionCheck check;
    check.name = std::move(name);
    check.predicted = predicted;
    check.count = count;
    check.empirical = n == 0 ? 0.0 : static_cast<double>(count) / static_cast<double>(n);
    check.interval = intervalFor(count, n, options);
    check.difference = check.empirical - predicted;
    // Predictions carry floating-point rounding (a sure objective may come out as 1 + 2e-16).
    check.covered = check.interval.lower <= predicted + kRounding && predicted - kRounding <= check.interval.upper;
    return check;
}

void checkSizes(const std::vector<std::string>& classNames, const planner::Objectives& objectives,
                const PolicyPrediction& prediction, const RolloutTally& tally) {
    const auto where = [&](const char* key) {
        return base::SourceLocation{"", 0, "validate: " + prediction.name + ": " + key};
    };
    if (prediction.outcomes.size() != classNames.size())
        throw base::InputError(where("outcomes"), "expected " + std::to_string(classNames.size()) +
                                                      " class probabilities, got " +
                                                      std::to_string(prediction.outcomes.size()));
    if (prediction.value.size() != objectives.size())
        throw base::InputError(where("value"), "expected " + std::to_string(objectives.size()) +
                                                   " objective values, got " + std::to_string(prediction.value.size()));
    if (tally.classes() != classNames.size())
        throw base::InputError(where("tally"), "expected counts for " + std::to_string(classNames.size()) +
                                                   " classes, got " + std::to_string(tally.classes()));
}

// Everything but the Holm step and the verdict.
PolicyValidation checkPolicy(const std::vector<std::string>& classNames, const planner::Objectives& objectives,
                             const PolicyPrediction& prediction, const RolloutTally& tally,
                             const ValidationOptions& options, const GofOptions& gofOptions) {
    checkSizes(classNames, objectives, prediction, tally);
    PolicyValidation v;
    v.prediction = prediction;
    v.rollouts = tally.total();
    v.completed = tally.completed();
    v.offModel = tally.offModel();
    v.firstOffModel = tally.firstOffModel();
    const auto& counts = tally.classCounts();
    for (std::size_t c = 0; c < classNames.size(); ++c)
        v.classes.push_back(proportion(classNames[c], prediction.outcomes[c], counts[c], v.completed, options));
    for (std::size_t i = 0; i < objectives.size(); ++i) {
        std::uint64_t reached = 0;
        for (std::size_t c = 0; c < classNames.size(); ++c)
            if ((objectives.classes[i] >> c) & 1u) reached += counts[c];
        v.objectives.push_back(proportion(objectives.names[i], prediction.value[i], reached, v.completed, options));
    }
    v.gof = goodnessOfFit(counts, prediction.outcomes, gofOptions);
    for (std::size_t c = 0; c < classNames.size(); ++c) {
        if (prediction.outcomes[c] > 0 || counts[c] == 0) continue;
        const auto& first = tally.firstInClass(c);
        POPLAR_ASSERT(first.has_value(), "a class was observed without a first rollout");
        if (!v.impossible) v.impossible = ImpossibleOutcome{0, c, *first};
        v.impossible->rollouts += counts[c];
        if (*first < v.impossible->rollout) {
            v.impossible->cls = c;
            v.impossible->rollout = *first;
        }
    }
    return v;
}

void decide(PolicyValidation& v, const std::vector<std::string>& classNames, double alpha) {
    if (v.impossible)
        v.reasons.push_back("impossible outcome: " + std::to_string(v.impossible->rollouts) + " rollout" +
                            (v.impossible->rollouts == 1 ? "" : "s") +
                            " ended in a class of predicted probability 0 (first: " + describe(v.impossible->rollout) +
                            ", in class " + classNames[v.impossible->cls] + ")");
    if (v.offModel > 0)
        v.reasons.push_back(std::to_string(v.offModel) + " rollout" + (v.offModel == 1 ? "" : "s") +
                            " left the model (first: " + describe(*v.firstOffModel) + ")");
    if (v.gofRejected && !v.impossible)
        v.reasons.push_back(std::string("goodness of fit rejected: ") + toString(v.gof.method) +
                            " p = " + detail::formatNumber(v.gof.pValue, "%.3g") + ", Holm-adjusted " +
                            detail::formatNumber(v.adjustedPValue, "%.3g") + " <= alpha " +
                            detail::formatNumber(alpha, "%g"));
    v.verdict = v.reasons.empty() ? Verdict::Pass : Verdict::Fail;
}

}  // namespace

RolloutTally::RolloutTally(std::vector<std::uint64_t> classCounts, std::vector<std::optional<RolloutId>> firstInClass,
                           std::uint64_t offModel, std::optional<RolloutId> firstOffModel)
    : classCounts_(std::move(classCounts)),
      firstInClass_(std::move(firstInClass)),
      offModel_(offModel),
      firstOffModel_(firstOffModel) {
    POPLAR_ASSERT(firstInClass_.size() == classCounts_.size(), "RolloutTally: one first rollout per class");
    for (std::size_t c = 0; c < classCounts_.size(); ++c)
        POPLAR_ASSERT(firstInClass_[c].has_value() == (classCounts_[c] > 0), "RolloutTally: first rollout of a class");
    POPLAR_ASSERT(firstOffModel_.has_value() == (offModel_ > 0), "RolloutTally: first off-model rollout");
}

void RolloutTally::recordClass(RolloutId id, std::size_t cls) {
    POPLAR_ASSERT(cls < classCounts_.size(), "RolloutTally::recordClass: class out of range");
    ++classCounts_[cls];
    keepFirst(firstInClass_[cls], id);
}

void RolloutTally::recordOffModel(RolloutId id) {
    ++offModel_;
    keepFirst(firstOffModel_, id);
}

void RolloutTally::merge(const RolloutTally& other) {
    POPLAR_ASSERT(other.classes() == classes(), "RolloutTally::merge: different classes");
    for (std::size_t c = 0; c < classes(); ++c) {
        classCounts_[c] += other.classCounts_[c];
        if (other.firstInClass_[c]) keepFirst(firstInClass_[c], *other.firstInClass_[c]);
    }
    offModel_ += other.offModel_;
    if (other.firstOffModel_) keepFirst(firstOffModel_, *other.firstOffModel_);
}

std::uint64_t RolloutTally::completed() const {
    std::uint64_t n = 0;
    for (auto c : classCounts_) n += c;
    return n;
}

const char* toString(IntervalMethod method) { return method == IntervalMethod::Wilson ? "wilson" : "clopper-pearson"; }

const char* toString(Verdict verdict) { return verdict == Verdict::Pass ? "PASS" : "FAIL"; }

std::uint64_t monteCarloSamplesFor(const ValidationOptions& options, std::size_t policies) {
    const double needed = std::ceil(10.0 * static_cast<double>(std::max<std::size_t>(policies, 1)) / options.alpha);
    return std::max(options.gof.monteCarloSamples, static_cast<std::uint64_t>(needed));
}

std::size_t ValidationResult::failures() const {
    return static_cast<std::size_t>(
        std::count_if(policies.begin(), policies.end(), [](const auto& p) { return p.verdict == Verdict::Fail; }));
}

ValidationResult validate(const std::vector<std::string>& classNames, const planner::Objectives& objectives,
                          std::span<const PolicyPrediction> predictions, std::span<const RolloutTally> tallies,
                          const ValidationOptions& options) {
    detail::requireOpenUnit(options.alpha, "validate", "alpha");
    detail::requireOpenUnit(options.level, "validate", "level");
    detail::require(predictions.size() == tallies.size(), "validate", "tallies", "must have one tally per policy",
                    static_cast<double>(tallies.size()));
    ValidationResult result;
    result.classNames = classNames;
    result.order = objectives.order;
    result.objectiveNames = objectives.names;
    result.options = options;
    GofOptions gof = options.gof;
    gof.monteCarloSamples = monteCarloSamplesFor(options, predictions.size());
    std::vector<double> pValues;
    for (std::size_t k = 0; k < predictions.size(); ++k) {
        gof.seed = base::CounterRng(options.gof.seed, k).next();
        result.policies.push_back(checkPolicy(classNames, objectives, predictions[k], tallies[k], options, gof));
        pValues.push_back(result.policies.back().gof.pValue);
    }
    const HolmResult holm = holmBonferroni(pValues, options.alpha);
    for (std::size_t k = 0; k < result.policies.size(); ++k) {
        auto& v = result.policies[k];
        v.adjustedPValue = holm.adjusted[k];
        v.gofRejected = holm.rejected[k];
        decide(v, classNames, options.alpha);
        if (v.verdict == Verdict::Fail) result.verdict = Verdict::Fail;
    }
    return result;
}

}  // namespace poplar::eval
