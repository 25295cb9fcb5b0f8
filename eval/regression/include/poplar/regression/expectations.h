#pragma once
/// \file
/// The `expect:` section of a scenario file: the results a regression run must reproduce (docs/regression.md).
///
/// ```yaml
/// expect:                      # a top-level section, anywhere in the file, starting its line
///   slow: true                 # optional (default false): `poplar regress` runs it only when asked (--slow)
///   model: {mdp_states: 10460, mdp_transitions: 280643, product_states: 36649, product_transitions: 946467}
///   policies:                  # one solve per weight vector (one weight per objective, normalised)
///     - weights: [0.25, 0.25, 0.25, 0.25]
///       order: weak            # optional (default: the scenario's `order:`, else weak): whose objectives
///       tolerance: 1e-9        # optional (default 1e-9): largest allowed |expected - got| of each entry
///       value: {p1: 0.2406, p2: 0.2933, p3: 0.9393, p4: 1}      # V_i per objective, by objective name
///       outcomes: {p1: 0.2406, p2: 0.0527, p3: 0.6986, p4: 0.0081}  # probability of each class
///   front: {epsilon: 1e-3, vertices: 18}  # vertices of the exact convex front at this epsilon (`order` optional)
///   validation:                # rollouts of the policies of the given weights, judged by eval::validate
///     - {engine: physics, seed: 1, rollouts: 2000, weights: [[0.25, 0.25, 0.25, 0.25]], verdict: PASS}
/// ```
///
/// Every key is optional except that a policy needs `weights` and `value` and/or `outcomes`, a front both keys,
/// and a validation `engine`, `seed`, `rollouts` and `verdict` (`weights` defaults to the equal weights, `alpha`
/// to 0.01). A policy, the front and a validation may name the stochastic `order` they are checked under. Every number
/// keeps the line and the text it was written with, so that messages name the line and an update re-emits what it does
/// not change verbatim.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "poplar/automata/pdfa.h"
#include "poplar/product/stochastic_order.h"
#include "poplar/validation/validation.h"

namespace poplar::eval {

/// A scalar as written in the file: its text and its 1-based line.
struct Written {
    std::string text;
    int line = 0;
};

/// The shortest text that reads back as exactly `x` (how an update writes the numbers it changes).
std::string numberText(double x);

/// A number with the way it was written (an empty text means "not written yet": numberText(value)).
struct ExpectedNumber {
    double value = 0;
    Written written;
};

/// An exact count with the way it was written.
struct ExpectedCount {
    std::uint64_t value = 0;
    Written written;
};

/// The four model sizes an expectation may fix, in the order the file lists them when rewritten.
enum class ModelSize { MdpStates, MdpTransitions, ProductStates, ProductTransitions };
inline constexpr ModelSize kModelSizes[] = {ModelSize::MdpStates, ModelSize::MdpTransitions, ModelSize::ProductStates,
                                            ModelSize::ProductTransitions};

/// The key of a size in the file: "mdp_states", "mdp_transitions", "product_states" or "product_transitions".
const char* keyOf(ModelSize size);

struct SizeExpectation {
    ModelSize size = ModelSize::MdpStates;
    ExpectedCount count;
};

/// One entry per name, in the names' order (the file keys them by name, in any order): the classes of the PDFA
/// for outcomes, the objectives of the order for values.
struct ClassVector {
    std::vector<std::string> names;
    std::vector<ExpectedNumber> entries;
    int line = 0;  ///< line of the key (`value:` or `outcomes:`)

    std::vector<double> values() const;
};

/// The solve of one weight vector.
/// The order an entry is checked under, and how the file wrote it (no text: inherited, not written).
struct ExpectedOrder {
    planner::StochasticOrder order = planner::StochasticOrder::weak;
    Written written;
};

struct PolicyExpectation {
    std::vector<ExpectedNumber> weights;  ///< as written (one per objective); normalised when solving
    ExpectedOrder order;
    std::optional<ExpectedNumber> tolerance;
    std::optional<ClassVector> value;     ///< V_i, one per objective of the order
    std::optional<ClassVector> outcomes;  ///< probability of each class
    int line = 0;                         ///< line of the entry

    /// The tolerance in force: the written one or kDefaultTolerance.
    double tol() const;
    /// The weights normalised to sum 1.
    std::vector<double> normalisedWeights() const;
    static constexpr double kDefaultTolerance = 1e-9;
};

/// The number of vertices of the exact convex front computed with `epsilon`.
struct FrontExpectation {
    ExpectedOrder order;
    ExpectedNumber epsilon;
    ExpectedCount vertices;
    int line = 0;
};

/// The verdict of validating the policies of `weights` with a fixed engine, seed and rollout count: the same
/// verdict as `poplar validate SCENARIO --engine E --seed S --rollouts N --weights ...` (one --weights each).
struct ValidationExpectation {
    std::string engine;  ///< "physics" or "model"
    Written engineWritten;
    ExpectedOrder order;
    ExpectedCount seed;
    ExpectedCount rollouts;
    std::optional<ExpectedNumber> alpha;  ///< family-wise level; default ValidationOptions::alpha
    /// Weight vectors (one policy each); empty when the file leaves them out, meaning the equal weights.
    std::vector<std::vector<ExpectedNumber>> weights;
    Verdict verdict = Verdict::Pass;
    Written verdictWritten;
    int line = 0;

    /// The normalised weight vectors of the validated policies (the equal weights over `objectives` objectives
    /// when none are written).
    std::vector<std::vector<double>> policies(std::size_t objectives) const;
    double alphaValue() const;
};

inline constexpr std::uint64_t kMaxValidationRollouts = 100'000'000;

/// A parsed `expect:` section.
struct Expectations {
    std::string file;  ///< the scenario file
    int line = 0;      ///< line of `expect:`
    Written slow;      ///< the `slow` mark as written (no text: not written; "true": left out unless asked, markedSlow)
    planner::StochasticOrder order = planner::StochasticOrder::weak;  ///< of the entries that name none
    std::vector<SizeExpectation> sizes;
    std::vector<PolicyExpectation> policies;
    std::optional<FrontExpectation> front;
    std::vector<ValidationExpectation> validations;
};

/// Where the `expect:` section is in a scenario's text: the bytes [offset, end).
struct ExpectSection {
    int line = 0;            ///< 1-based line of `expect:`
    std::size_t offset = 0;  ///< byte offset of the start of that line
    /// Byte offset just past the section: the start of the line of the next top-level key (or the end of the text),
    /// less the blank lines and column-0 comments right before it, which belong to what follows.
    std::size_t end = 0;
};

/// Finds the top-level `expect:` key of scenario YAML text, in any position among the top-level keys. Throws
/// InputError naming the file and line unless it starts its line (block style), since an update replaces the
/// section's lines. No section: nullopt.
std::optional<ExpectSection> findExpectSection(const std::string& yamlText, const std::string& sourceName);

/// Whether the `expect:` section of scenario YAML text marks the scenario slow (`slow: true`), so that
/// `poplar regress` leaves it out unless asked (`--slow`). Reads the section's top-level keys only, never the
/// preferences or the world, so that a run decides to skip a scenario without building its model. Throws InputError
/// naming the file, line and key for a `slow` other than an unquoted true or false, and for an unknown or repeated
/// key of the section. No section: false.
bool markedSlow(const std::string& yamlText, const std::string& sourceName);

/// Parses the `expect:` section of scenario YAML text read from `sourceName`, against the scenario's PDFA
/// (class names; the objectives of each entry's order: number of weights, value names); entries without an
/// `order` take `order`. Throws InputError naming the file, the line and the dotted key (e.g.
/// `expect.policies[0].outcomes.p5`) of any problem; unknown and duplicate keys are errors. No section: nullopt.
std::optional<Expectations> parseExpectations(const std::string& yamlText, const std::string& sourceName,
                                              const planner::Pdfa& pdfa,
                                              planner::StochasticOrder order = planner::StochasticOrder::weak);

}  // namespace poplar::eval
