// Validation aggregation on hand-made counts: per-class and per-objective frequencies and intervals, the choice of
// test, Holm's step-down correction across policies, impossible outcomes and off-model rollouts, and the
// calibration of the verdict on data drawn from the prediction itself.
#include <catch2/catch.hpp>
#include <cmath>
#include <vector>

#include "poplar/base/errors.h"
#include "poplar/base/random.h"
#include "poplar/io/pdfa_yaml.h"
#include "poplar/product/orders.h"
#include "poplar/stats/acceptance_band.h"
#include "poplar/stats/sampling.h"
#include "poplar/validation/validation.h"

using namespace poplar;
using namespace poplar::eval;

namespace {

// Two classes a and b, objectives "reach {a}" and "reach {a, b}" (a preferred to b).
planner::Objectives twoClassObjectives() {
    planner::Objectives o;
    o.names = {"a", "b"};
    o.classes = {0b01, 0b11};
    return o;
}
const std::vector<std::string> kTwoClasses{"a", "b"};

PolicyPrediction halfHalf(const std::string& name) { return {name, {0.5, 0.5}, {0.5, 0.5}, {0.5, 1.0}}; }

// k rollouts in class a then n - k in class b, indices 0..n-1 of seed 1.
RolloutTally split(std::uint64_t k, std::uint64_t n) {
    RolloutTally t(2);
    for (std::uint64_t i = 0; i < n; ++i) t.recordClass({1, i}, i < k ? 0 : 1);
    return t;
}

// The G-test p-value of (k, n - k) against (1/2, 1/2), computed independently: G = 2 sum O ln(2 O / n) and the
// chi-square(1) survival function erfc(sqrt(G / 2)).
double halfHalfPValue(double k, double n) {
    const double g = 2 * (k * std::log(2 * k / n) + (n - k) * std::log(2 * (n - k) / n));
    return std::erfc(std::sqrt(g / 2));
}

}  // namespace

TEST_CASE("Tally: counts, first rollout of each class and off-model, in any order and merged", "[validation]") {
    RolloutTally t(3);
    t.recordClass({7, 40}, 2);
    t.recordClass({7, 17}, 2);
    t.recordClass({7, 3}, 0);
    t.recordOffModel({7, 90});
    RolloutTally u(3);
    u.recordClass({7, 5}, 2);
    u.recordOffModel({7, 33});
    t.merge(u);
    CHECK(t.classCounts() == std::vector<std::uint64_t>{1, 0, 3});
    CHECK(t.completed() == 4);
    CHECK(t.offModel() == 2);
    CHECK(t.total() == 6);
    CHECK(t.firstInClass(0) == RolloutId{7, 3});
    CHECK_FALSE(t.firstInClass(1).has_value());
    CHECK(t.firstInClass(2) == RolloutId{7, 5});
    CHECK(t.firstOffModel() == RolloutId{7, 33});
    // The same tally from its parts (as a reduction over processes builds it) validates identically.
    const RolloutTally parts({1, 0, 3}, {RolloutId{7, 3}, std::nullopt, RolloutId{7, 5}}, 2, RolloutId{7, 33});
    CHECK(parts.classCounts() == t.classCounts());
    CHECK(parts.firstInClass(2) == t.firstInClass(2));
    CHECK(parts.total() == 6);
}

TEST_CASE("Classes and objectives: frequencies, Wilson and Clopper-Pearson intervals by hand", "[validation]") {
    // 60 of 100 in class a. Wilson 95 %: z^2 = 3.841459, centre (0.6 + z^2/200) / (1 + z^2/100) = 0.596301,
    // half-width z sqrt(0.0024 + z^2/40000) / 1.0384146 = 0.094298.
    const std::vector<PolicyPrediction> predictions{halfHalf("p")};
    const std::vector<RolloutTally> tallies{split(60, 100)};
    const ValidationResult r = validate(kTwoClasses, twoClassObjectives(), predictions, tallies);
    REQUIRE(r.policies.size() == 1);
    const PolicyValidation& v = r.policies[0];
    CHECK(v.rollouts == 100);
    CHECK(v.completed == 100);
    REQUIRE(v.classes.size() == 2);
    CHECK(v.classes[0].name == "a");
    CHECK(v.classes[0].count == 60);
    CHECK(v.classes[0].empirical == Approx(0.6));
    CHECK(v.classes[0].difference == Approx(0.1));
    CHECK(v.classes[0].interval.lower == Approx(0.502003).margin(1e-6));
    CHECK(v.classes[0].interval.upper == Approx(0.690599).margin(1e-6));
    CHECK_FALSE(v.classes[0].covered);  // 0.5 < 0.502
    CHECK(v.classes[1].interval.lower == Approx(1 - 0.690599).margin(1e-6));
    CHECK_FALSE(v.classes[1].covered);
    // Objective a = class a; objective {a, b} is reached by every rollout: 100/100, Wilson [1 - z^2/(n + z^2), 1].
    REQUIRE(v.objectives.size() == 2);
    CHECK(v.objectives[0].count == 60);
    CHECK(v.objectives[1].count == 100);
    CHECK(v.objectives[1].empirical == 1.0);
    CHECK(v.objectives[1].interval.lower == Approx(100 / (100 + 3.841459)).margin(1e-6));
    CHECK(v.objectives[1].interval.upper == Approx(1.0));
    CHECK(v.objectives[1].covered);
    // A sure objective predicted with rounding above 1 (as the planner's sums give it) is still covered.
    const std::vector<PolicyPrediction> rounded{{"p", {0.5, 0.5}, {0.5, 0.5}, {0.5, 1.0000000000000002}}};
    CHECK(validate(kTwoClasses, twoClassObjectives(), rounded, tallies).policies[0].objectives[1].covered);
    // Expected counts 50 >= 5: the asymptotic G-test, G = 2 (60 ln 1.2 + 40 ln 0.8) = 4.027, p = 0.0448.
    CHECK(v.gof.method == GofMethod::GTest);
    CHECK(v.gof.statistic == Approx(2 * (60 * std::log(1.2) + 40 * std::log(0.8))));
    CHECK(v.gof.pValue == Approx(halfHalfPValue(60, 100)));
    CHECK(v.adjustedPValue == Approx(v.gof.pValue));  // one policy: Holm changes nothing
    CHECK(v.verdict == Verdict::Pass);                // 0.0448 > alpha = 0.01
    CHECK(v.reasons.empty());

    // Clopper-Pearson for 0 of 10: upper 1 - 0.025^(1/10) (I_x(1, 10) = 1 - (1 - x)^10 = 0.975).
    ValidationOptions cp;
    cp.interval = IntervalMethod::ClopperPearson;
    const std::vector<RolloutTally> few{split(0, 10)};
    const ValidationResult c = validate(kTwoClasses, twoClassObjectives(), predictions, few, cp);
    CHECK(c.policies[0].classes[0].interval.lower == 0);
    CHECK(c.policies[0].classes[0].interval.upper == Approx(1 - std::pow(0.025, 0.1)).epsilon(1e-10));
}

TEST_CASE("Objectives count the rollouts in the up-closure of each class (the garden's PDFA)", "[validation]") {
    const planner::Pdfa pdfa = planner::loadPdfa(std::string(POPLAR_SOURCE_DIR) + "/scenarios/garden.pdfa.yaml");
    const planner::Objectives objectives = planner::makeObjectives(pdfa);
    // Up-closures: p1 -> {p1}, p2 -> {p1, p2}, p3 -> {p1, p3}, p4 -> all four.
    const std::vector<double> outcomes{0.2406, 0.0527, 0.6986, 0.0081};
    const std::vector<PolicyPrediction> predictions{
        {"equal", {0.25, 0.25, 0.25, 0.25}, outcomes, objectives.valueOf(outcomes)}};
    RolloutTally t(4);
    const std::vector<std::uint64_t> counts{240, 53, 699, 8};
    std::uint64_t index = 0;
    for (std::size_t c = 0; c < 4; ++c)
        for (std::uint64_t k = 0; k < counts[c]; ++k) t.recordClass({3, index++}, c);
    const std::vector<RolloutTally> tallies{t};
    const ValidationResult r = validate(pdfa.classNames(), objectives, predictions, tallies);
    const auto& o = r.policies[0].objectives;
    REQUIRE(o.size() == 4);
    CHECK(o[0].count == 240);
    CHECK(o[1].count == 240 + 53);
    CHECK(o[2].count == 240 + 699);
    CHECK(o[3].count == 1000);
    CHECK(o[1].predicted == Approx(0.2406 + 0.0527));
    CHECK(o[2].empirical == Approx(0.939));
    CHECK(o[2].difference == Approx(0.939 - (0.2406 + 0.6986)));
    // Expected counts 240.6, 52.7, 698.6, 8.1: all >= 5, so the G-test with 3 degrees of freedom.
    CHECK(r.policies[0].gof.method == GofMethod::GTest);
    CHECK(r.policies[0].gof.degreesOfFreedom == 3);
    CHECK(r.verdict == Verdict::Pass);
}

TEST_CASE("Holm's step-down correction across policies decides the verdicts", "[validation]") {
    // p-values by hand (two classes, 1000 rollouts, predicted 1/2 each): k = 549 -> 0.00193, 545 -> 0.00440,
    // 541 -> 0.00947, 510 -> 0.527.
    const double p549 = halfHalfPValue(549, 1000), p545 = halfHalfPValue(545, 1000);
    const double p541 = halfHalfPValue(541, 1000), p510 = halfHalfPValue(510, 1000);
    REQUIRE(p549 == Approx(0.0019253).epsilon(1e-4));
    REQUIRE(p545 == Approx(0.0043998).epsilon(1e-4));

    SECTION("three policies: both small p-values are rejected, although Bonferroni would keep the second") {
        // Sorted thresholds alpha/3 = 0.00333, alpha/2 = 0.005, alpha = 0.01: 0.00193 and 0.00440 pass under
        // them, 0.527 does not. Bonferroni (alpha/3 for all) would not reject 0.00440.
        REQUIRE(3 * p545 > 0.01);
        const std::vector<PolicyPrediction> predictions{halfHalf("x"), halfHalf("y"), halfHalf("z")};
        const std::vector<RolloutTally> tallies{split(545, 1000), split(510, 1000), split(549, 1000)};
        const ValidationResult r = validate(kTwoClasses, twoClassObjectives(), predictions, tallies);
        CHECK(r.policies[0].adjustedPValue == Approx(std::max(3 * p549, 2 * p545)));
        CHECK(r.policies[1].adjustedPValue == Approx(std::max(2 * p545, p510)));
        CHECK(r.policies[2].adjustedPValue == Approx(3 * p549));
        CHECK(r.policies[0].verdict == Verdict::Fail);
        CHECK(r.policies[1].verdict == Verdict::Pass);
        CHECK(r.policies[2].verdict == Verdict::Fail);
        CHECK(r.verdict == Verdict::Fail);
        CHECK(r.failures() == 2);
        REQUIRE(r.policies[0].reasons.size() == 1);
        CHECK(r.policies[0].reasons[0].find("goodness of fit rejected: G-test") != std::string::npos);
    }
    SECTION("four policies: Holm stops at the first acceptance, even below alpha") {
        // Thresholds alpha/4 = 0.0025 (0.00193: reject), alpha/3 = 0.00333 (0.00440: accept, stop): 0.00947
        // is then accepted although it is below alpha.
        const std::vector<PolicyPrediction> predictions{halfHalf("w"), halfHalf("x"), halfHalf("y"), halfHalf("z")};
        const std::vector<RolloutTally> tallies{split(541, 1000), split(549, 1000), split(510, 1000), split(545, 1000)};
        const ValidationResult r = validate(kTwoClasses, twoClassObjectives(), predictions, tallies);
        CHECK(r.policies[0].gof.pValue < 0.01);
        CHECK(r.policies[0].verdict == Verdict::Pass);
        CHECK(r.policies[1].verdict == Verdict::Fail);
        CHECK(r.policies[2].verdict == Verdict::Pass);
        CHECK(r.policies[3].verdict == Verdict::Pass);
        CHECK(r.policies[3].adjustedPValue == Approx(3 * p545));
        CHECK(r.policies[0].adjustedPValue == Approx(std::max(3 * p545, 2 * p541)));
        CHECK(r.failures() == 1);
    }
    SECTION("alpha moves the verdicts") {
        const std::vector<PolicyPrediction> predictions{halfHalf("x")};
        const std::vector<RolloutTally> tallies{split(541, 1000)};
        ValidationOptions strict, loose;
        strict.alpha = 0.005;
        loose.alpha = 0.01;
        CHECK(validate(kTwoClasses, twoClassObjectives(), predictions, tallies, strict).verdict == Verdict::Pass);
        CHECK(validate(kTwoClasses, twoClassObjectives(), predictions, tallies, loose).verdict == Verdict::Fail);
    }
}

TEST_CASE("A rollout in a class of predicted probability 0 fails at once, naming that rollout", "[validation]") {
    const std::vector<std::string> classes{"a", "b", "c"};
    planner::Objectives objectives;
    objectives.names = classes;
    objectives.classes = {0b001, 0b011, 0b111};
    const std::vector<PolicyPrediction> predictions{{"fine", {}, {0.5, 0.5, 0}, {0.5, 1, 1}},
                                                    {"broken", {}, {0.5, 0.5, 0}, {0.5, 1, 1}}};
    RolloutTally fine(3), broken(3);
    for (std::uint64_t i = 0; i < 1000; ++i) fine.recordClass({9, i}, i % 2);
    for (std::uint64_t i = 0; i < 1000; ++i) broken.recordClass({9, i}, i == 641 || i == 120 ? 2 : i % 2);
    const std::vector<RolloutTally> tallies{fine, broken};
    const ValidationResult r = validate(classes, objectives, predictions, tallies);
    CHECK(r.policies[0].verdict == Verdict::Pass);
    CHECK(r.policies[0].gof.pValue == Approx(1.0));  // exactly the prediction: G = 0
    const PolicyValidation& v = r.policies[1];
    CHECK(v.verdict == Verdict::Fail);
    REQUIRE(v.impossible.has_value());
    CHECK(v.impossible->rollouts == 2);
    CHECK(v.impossible->cls == 2);
    CHECK(v.impossible->rollout == RolloutId{9, 120});
    CHECK(v.gof.pValue == 0);
    REQUIRE(v.reasons.size() == 1);  // the impossibility, not a second goodness-of-fit reason
    CHECK(v.reasons[0] ==
          "impossible outcome: 2 rollouts ended in a class of predicted probability 0 (first: rollout 120 of seed 9, "
          "in class c)");
    // With two impossible classes the earliest rollout is named, whichever class it is in.
    planner::Objectives four;
    four.names = {"a", "b", "c", "d"};
    four.classes = {0b0001, 0b0011, 0b0111, 0b1111};
    const std::vector<PolicyPrediction> twoZero{{"two", {}, {0.5, 0.5, 0, 0}, {0.5, 1, 1, 1}}};
    RolloutTally t(4);
    for (std::uint64_t i = 0; i < 100; ++i) t.recordClass({9, i}, i == 50 ? 2 : i == 7 || i == 80 ? 3 : i % 2);
    const std::vector<RolloutTally> twoTallies{t};
    const ValidationResult twoResult = validate({"a", "b", "c", "d"}, four, twoZero, twoTallies);
    const PolicyValidation& w = twoResult.policies[0];
    REQUIRE(w.impossible.has_value());
    CHECK(w.impossible->rollouts == 3);
    CHECK(w.impossible->cls == 3);
    CHECK(w.impossible->rollout == RolloutId{9, 7});
    // Even among 1000 policies (Holm multiplies by up to 1000) a p-value of 0 stays rejected.
    std::vector<PolicyPrediction> many(1000, predictions[0]);
    std::vector<RolloutTally> manyTallies(1000, fine);
    many.back() = predictions[1];
    manyTallies.back() = broken;
    CHECK(validate(classes, objectives, many, manyTallies).failures() == 1);
}

TEST_CASE("Off-model rollouts fail the policy with the first one, whatever the counts", "[validation]") {
    RolloutTally t = split(500, 1000);  // exactly the prediction
    t.recordOffModel({1, 1207});
    t.recordOffModel({1, 1003});
    const std::vector<PolicyPrediction> predictions{halfHalf("p")};
    const std::vector<RolloutTally> tallies{t};
    const ValidationResult r = validate(kTwoClasses, twoClassObjectives(), predictions, tallies);
    const PolicyValidation& v = r.policies[0];
    CHECK(v.rollouts == 1002);
    CHECK(v.completed == 1000);
    CHECK(v.classes[0].empirical == 0.5);  // frequencies are over the rollouts that ended in a class
    CHECK(v.gof.pValue == Approx(1.0));
    CHECK_FALSE(v.gofRejected);
    CHECK(v.offModel == 2);
    CHECK(v.firstOffModel == RolloutId{1, 1003});
    CHECK(v.verdict == Verdict::Fail);
    REQUIRE(v.reasons.size() == 1);
    CHECK(v.reasons[0] == "2 rollouts left the model (first: rollout 1003 of seed 1)");
}

TEST_CASE("Small expected counts use the Monte Carlo G-test, with enough tables for the family", "[validation]") {
    ValidationOptions options;  // alpha 0.01, 9999 tables at least
    CHECK(monteCarloSamplesFor(options, 1) == 9999);
    CHECK(monteCarloSamplesFor(options, 424) == 424'000);  // 10 m / alpha: 1 / (samples + 1) < alpha / (10 m)
    CHECK(monteCarloSamplesFor(options, 1974) == 1'974'000);

    // Predicted (0.99, 0.01) over 100 rollouts: expected 1 in class b, below 5.
    const std::vector<PolicyPrediction> predictions{{"rare", {}, {0.99, 0.01}, {0.99, 1.0}}};
    RolloutTally t(2);
    for (std::uint64_t i = 0; i < 100; ++i) t.recordClass({2, i}, i < 95 ? 0 : 1);
    const std::vector<RolloutTally> tallies{t};
    const ValidationResult r = validate(kTwoClasses, twoClassObjectives(), predictions, tallies);
    const GofResult& g = r.policies[0].gof;
    CHECK(g.method == GofMethod::MonteCarloG);
    CHECK(g.samples == 9999);
    CHECK(g.minExpected == Approx(1.0));
    // The exact p-value: P(G(K) >= G(5)) for K ~ Bin(100, 0.01), by enumeration.
    const auto gOf = [](double k) {
        const double a = 100 - k;
        return 2 * ((a > 0 ? a * std::log(a / 99) : 0) + (k > 0 ? k * std::log(k) : 0));
    };
    double exact = 0;
    for (int k = 0; k <= 100; ++k)
        if (gOf(k) >= gOf(5) * (1 - 1e-12))
            exact += std::exp(std::lgamma(101) - std::lgamma(k + 1) - std::lgamma(101 - k) + k * std::log(0.01) +
                              (100 - k) * std::log(0.99));
    // The Monte Carlo estimate is within 5 standard errors of it.
    CHECK(std::abs(g.pValue - exact) < 5 * std::sqrt(exact * (1 - exact) / 9999) + 1e-4);
    // Reproducible: the same inputs give the same p-value; another seed another one.
    CHECK(validate(kTwoClasses, twoClassObjectives(), predictions, tallies).policies[0].gof.pValue == g.pValue);
    ValidationOptions other;
    other.gof.seed = 12345;
    CHECK(validate(kTwoClasses, twoClassObjectives(), predictions, tallies, other).policies[0].gof.pValue != g.pValue);
}

TEST_CASE("Inconsistent inputs are input errors", "[validation]") {
    const std::vector<PolicyPrediction> predictions{halfHalf("p")};
    const std::vector<RolloutTally> wrongClasses{RolloutTally(3)};
    CHECK_THROWS_AS(validate(kTwoClasses, twoClassObjectives(), predictions, wrongClasses), base::InputError);
    const std::vector<RolloutTally> none;
    CHECK_THROWS_AS(validate(kTwoClasses, twoClassObjectives(), predictions, none), base::InputError);
    const std::vector<PolicyPrediction> badValue{{"p", {}, {0.5, 0.5}, {0.5}}};
    const std::vector<RolloutTally> one{split(5, 10)};
    CHECK_THROWS_AS(validate(kTwoClasses, twoClassObjectives(), badValue, one), base::InputError);
    ValidationOptions badAlpha;
    badAlpha.alpha = 0;
    CHECK_THROWS_AS(validate(kTwoClasses, twoClassObjectives(), predictions, one, badAlpha), base::InputError);
}

TEST_CASE("Calibration on data drawn from the prediction: false alarms at rate alpha", "[validation]") {
    // 1000 independent seeds, each a tally of 2000 rollouts drawn from the garden's equal-weight prediction
    // (smallest expected count 16: the G-test). The number of FAIL verdicts must lie in the exact 99.9 %
    // acceptance band of Bin(1000, alpha), for alpha 0.01 and 0.05.
    const std::vector<double> outcomes{0.2406, 0.0527, 0.6986, 0.0081};
    const std::vector<std::string> classes{"p1", "p2", "p3", "p4"};
    planner::Objectives objectives;
    objectives.names = classes;
    objectives.classes = {0b0001, 0b0011, 0b0101, 0b1111};
    const std::vector<PolicyPrediction> predictions{{"equal", {}, outcomes, objectives.valueOf(outcomes)}};
    constexpr std::uint64_t kSeeds = 1000, kRollouts = 2000;
    for (const double alpha : {0.01, 0.05}) {
        ValidationOptions options;
        options.alpha = alpha;
        std::uint64_t alarms = 0;
        for (std::uint64_t seed = 0; seed < kSeeds; ++seed) {
            base::CounterRng rng(seed, 0);
            std::vector<std::uint64_t> counts(4);
            sampleMultinomial(rng, kRollouts, outcomes, counts);
            RolloutTally t(4);
            std::uint64_t index = 0;
            for (std::size_t c = 0; c < 4; ++c)
                for (std::uint64_t k = 0; k < counts[c]; ++k) t.recordClass({seed, index++}, c);
            const std::vector<RolloutTally> tallies{t};
            if (validate(classes, objectives, predictions, tallies, options).verdict == Verdict::Fail) ++alarms;
        }
        const CountBand band = binomialAcceptanceBand(kSeeds, alpha, 0.999);
        INFO("alpha " << alpha << ": " << alarms << " false alarms of " << kSeeds << ", band [" << band.lo << ", "
                      << band.hi << "]");
        CHECK(band.contains(alarms));
    }
}
