#pragma once
/// \file
/// Labels and alphabets (docs/preferences.md, "Alphabet"): a label is the set of propositions that hold at one
/// step of a trace; the alphabet is the set of labels traces are made of. Formula DFAs, minimisation and the
/// completeness check read only the alphabet's labels.

#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "poplar/base/errors.h"

namespace poplar::planner {

/// A label as a bitset over the specification's propositions (bit i = proposition i holds): a symbol of the PDFA
/// (poplar/automata/pdfa.h), not an MDP Label, whose bits follow the MDP's propositions.
using Symbol = std::uint32_t;

/// Which labels traces are made of.
class Alphabet {
  public:
    enum class Kind : std::uint8_t {
        kPowerset,    ///< every subset of the propositions (the default)
        kSingletons,  ///< the empty label and the one-proposition labels
        kExplicit,    ///< a given list
    };

    /// The powerset alphabet.
    Alphabet() = default;
    static Alphabet singletons();
    /// An explicit list: each label is a list of proposition names; `lines` (optional) gives each label's source
    /// line for messages.
    static Alphabet explicitLabels(std::vector<std::vector<std::string>> labels, std::vector<int> lines = {});
    /// "powerset" or "singletons"; anything else is an InputError at `where`.
    static Alphabet fromName(std::string_view name, const base::SourceLocation& where);

    Kind kind() const { return kind_; }
    /// "powerset", "singletons" or "explicit".
    std::string name() const;

    /// The labels over `propositions`: the powerset in increasing bitset order, the singletons as the empty label
    /// and then one label per proposition in order, an explicit list in its order. An explicit label naming an
    /// unknown proposition, a repeated label or an empty list is an InputError at `where` (with the label's line
    /// when known).
    std::vector<Symbol> labels(const std::vector<std::string>& propositions, const base::SourceLocation& where) const;

  private:
    Kind kind_ = Kind::kPowerset;
    std::vector<std::vector<std::string>> explicit_;
    std::vector<int> lines_;
};

/// A label as a set, "{tulip, daisy}" ("{}" for the empty label).
std::string formatLabel(Symbol label, const std::vector<std::string>& propositions);

/// A trace in the syntax of `poplar prefs --trace`: the labels separated by ';', each label its propositions
/// separated by ',' (the empty label is empty text), e.g. "tulip;;daisy,orchid".
std::string formatTrace(std::span<const Symbol> trace, const std::vector<std::string>& propositions);

/// The labels of a trace in formatTrace's syntax, each as its proposition names (spaces around a name ignored):
/// "tulip;;daisy,orchid" gives [[tulip], [], [daisy, orchid]]. An empty name next to a ',' is an InputError at
/// `where`.
std::vector<std::vector<std::string>> splitTrace(std::string_view text, const base::SourceLocation& where);

/// formatTrace's inverse: a proposition that is not one of `propositions`, or one named twice in a label, is an
/// InputError at `where` naming it and its label's position.
std::vector<Symbol> parseTrace(std::string_view text, const std::vector<std::string>& propositions,
                               const base::SourceLocation& where);

}  // namespace poplar::planner
