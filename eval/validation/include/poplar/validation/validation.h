#pragma once
/// \file
/// Validation of planned policies against rollouts: for each policy, the empirical frequency of every outcome
/// class and every objective with a confidence interval next to the planner's prediction, a goodness-of-fit test
/// of the class counts, Holm's correction across the policies, and a PASS/FAIL verdict.
///
/// The verdict of a policy is FAIL when any of these holds, and PASS otherwise:
/// - a rollout ended in a class the planner gives probability 0 (an impossible outcome; reported with the first
///   such rollout, so it can be replayed);
/// - a rollout left the model (the simulator reached an abstract state the product never reaches; reported with
///   the first one);
/// - the goodness-of-fit hypothesis "the class counts are multinomial with the predicted probabilities" is
///   rejected at family-wise level alpha by Holm's step-down procedure over all validated policies.
/// The per-class and per-objective intervals are descriptive: they are not part of the verdict (with many classes
/// and policies some 95 % intervals miss by chance; the test accounts for that, the intervals do not).
///
/// This file is independent of the simulator: it aggregates tallies, however they were produced.

#include <compare>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "poplar/product/product.h"
#include "poplar/stats/gof.h"
#include "poplar/stats/intervals.h"

namespace poplar::eval {

/// One rollout, named so that it can be replayed: the run's seed and the rollout's index within the run.
struct RolloutId {
    std::uint64_t seed = 0;
    std::uint64_t index = 0;
    friend auto operator<=>(const RolloutId&, const RolloutId&) = default;  ///< by seed, then index
};

/// What the rollouts of one policy produced: how many ended in each class, how many left the model, and the
/// first rollout (lowest index) of each kind. Rollouts may be recorded in any order and tallies merged.
class RolloutTally {
  public:
    explicit RolloutTally(std::size_t classes = 0) : classCounts_(classes, 0), firstInClass_(classes) {}
    /// A tally from its parts (e.g. the totals of several processes): one count and one first rollout per class,
    /// each first rollout set exactly when its count is positive, and likewise for the off-model rollouts.
    RolloutTally(std::vector<std::uint64_t> classCounts, std::vector<std::optional<RolloutId>> firstInClass,
                 std::uint64_t offModel, std::optional<RolloutId> firstOffModel);

    /// A rollout that ended in class `cls` (< classes()).
    void recordClass(RolloutId id, std::size_t cls);
    /// A rollout that reached an abstract state the product never reaches (it has no class).
    void recordOffModel(RolloutId id);
    /// Adds another tally of the same classes (e.g. one thread's share).
    void merge(const RolloutTally& other);

    std::size_t classes() const { return classCounts_.size(); }
    const std::vector<std::uint64_t>& classCounts() const { return classCounts_; }
    /// The first rollout that ended in class c, if any.
    const std::optional<RolloutId>& firstInClass(std::size_t c) const { return firstInClass_[c]; }
    std::uint64_t offModel() const { return offModel_; }
    const std::optional<RolloutId>& firstOffModel() const { return firstOffModel_; }
    /// Rollouts that ended in a class.
    std::uint64_t completed() const;
    /// All recorded rollouts.
    std::uint64_t total() const { return completed() + offModel_; }

  private:
    std::vector<std::uint64_t> classCounts_;
    std::vector<std::optional<RolloutId>> firstInClass_;
    std::uint64_t offModel_ = 0;
    std::optional<RolloutId> firstOffModel_;
};

/// What the planner predicts for one policy.
struct PolicyPrediction {
    std::string name;              ///< how reports name it, e.g. "weights 1" or "vertex 7"
    std::vector<double> weights;   ///< the weight vector it was solved for (may be empty, e.g. for a mixture)
    std::vector<double> outcomes;  ///< probability of ending in each class
    std::vector<double> value;     ///< V_i = Pr(reach Z_i), one per objective
};

enum class IntervalMethod { Wilson, ClopperPearson };

/// "wilson" or "clopper-pearson" (the CLI spelling).
const char* toString(IntervalMethod method);

struct ValidationOptions {
    double alpha = 0.01;  ///< family-wise error rate of the goodness-of-fit verdicts, in (0, 1)
    double level = 0.95;  ///< confidence level of the per-class and per-objective intervals, in (0, 1)
    IntervalMethod interval = IntervalMethod::Wilson;
    /// Goodness of fit: the G-test, or the Monte Carlo G-test below gof.minExpected. The Monte Carlo test draws
    /// max(gof.monteCarloSamples, ceil(10 m / alpha)) tables for m policies, so that its smallest p-value
    /// 1 / (samples + 1) never keeps Holm's first step (threshold alpha / m) from rejecting; policy k's tables
    /// use the seed CounterRng(gof.seed, k).next().
    GofOptions gof;
};

/// Monte Carlo tables drawn per policy when `policies` policies are validated (see ValidationOptions::gof).
std::uint64_t monteCarloSamplesFor(const ValidationOptions& options, std::size_t policies);

/// Observed against predicted for one class or one objective.
struct ProportionCheck {
    std::string name;
    double predicted = 0;
    std::uint64_t count = 0;  ///< rollouts ending in the class (or in Z_i)
    double empirical = 0;     ///< count / completed rollouts (0 when none completed)
    Interval interval;        ///< confidence interval of the empirical proportion
    double difference = 0;    ///< empirical - predicted
    bool covered = true;      ///< the interval contains the prediction (within 1e-12, for rounding)
};

enum class Verdict { Pass, Fail };

/// "PASS" or "FAIL".
const char* toString(Verdict verdict);

/// Rollouts that ended in classes the planner gives probability 0: how many, and the first of them (lowest
/// (seed, index)) with its class.
struct ImpossibleOutcome {
    std::uint64_t rollouts = 0;
    std::size_t cls = 0;
    RolloutId rollout;
};

/// The validation of one policy.
struct PolicyValidation {
    PolicyPrediction prediction;
    std::uint64_t rollouts = 0;   ///< all rollouts, off-model ones included
    std::uint64_t completed = 0;  ///< rollouts that ended in a class (the denominator of the frequencies)
    std::vector<ProportionCheck> classes;
    std::vector<ProportionCheck> objectives;
    GofResult gof;              ///< of the class counts against the prediction
    double adjustedPValue = 1;  ///< Holm-adjusted over all validated policies
    bool gofRejected = false;   ///< adjustedPValue <= alpha
    std::optional<ImpossibleOutcome> impossible;
    std::uint64_t offModel = 0;
    std::optional<RolloutId> firstOffModel;
    Verdict verdict = Verdict::Pass;
    std::vector<std::string> reasons;  ///< why it failed, readable, one per failed condition (empty on PASS)
};

/// The validation of a family of policies.
struct ValidationResult {
    std::vector<std::string> classNames;
    planner::StochasticOrder order = planner::StochasticOrder::weak;  ///< whose objectives were checked
    std::vector<std::string> objectiveNames;
    ValidationOptions options;
    std::vector<PolicyValidation> policies;
    Verdict verdict = Verdict::Pass;  ///< FAIL when any policy fails

    std::size_t failures() const;
};

/// Validates each policy's tally against its prediction (tallies[k] belongs to predictions[k]; every tally has
/// one count per class and every prediction one outcome per class and one value per objective), with Holm's
/// correction across all of them. Throws InputError on inconsistent sizes or options.
ValidationResult validate(const std::vector<std::string>& classNames, const planner::Objectives& objectives,
                          std::span<const PolicyPrediction> predictions, std::span<const RolloutTally> tallies,
                          const ValidationOptions& options = {});

}  // namespace poplar::eval
