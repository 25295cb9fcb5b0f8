#pragma once
/// \file
/// Memoryless policies on a SparseModel (typically the product) as JSON and as CSV, written and read back: one
/// entry per state with choices (goal states have none), with the state's readable name and the
/// chosen action(s) with their probabilities. The formats are described in docs/interop.md.

#include <filesystem>
#include <functional>
#include <ostream>
#include <string>
#include <string_view>

#include "poplar/model/sparse_model.h"
#include "poplar/solve/policy.h"

namespace poplar::planner {

/// Readable name of a state, e.g. productStateName bound to its product, MDP and PDFA.
using StateNameFn = std::function<std::string(StateId)>;

/// Writes the policy as JSON: {"format": "poplar-policy", "version": 1, "deterministic", "num_states",
/// "num_rows", "states": [{"state", "name", "choices": [{"choice", "action", "probability"}]}]}, one state per
/// line; only choices with positive probability are listed. `name` may be empty (no "name" fields).
void writePolicyJson(std::ostream& out, const SparseModel& model, const Policy& policy, const StateNameFn& name);
/// The same, written atomically to `path`.
void writePolicyJson(const std::filesystem::path& path, const SparseModel& model, const Policy& policy,
                     const StateNameFn& name);

/// Writes the policy as CSV with the header state,name,actions,choices,probabilities: one row per state with
/// choices; a stochastic state lists its actions, choice indices and probabilities separated by ';'.
void writePolicyCsv(std::ostream& out, const SparseModel& model, const Policy& policy, const StateNameFn& name);
/// The same, written atomically to `path`.
void writePolicyCsv(const std::filesystem::path& path, const SparseModel& model, const Policy& policy,
                    const StateNameFn& name);

/// Parses a policy JSON (as written by writePolicyJson; "choice" or "action" may be left out when the other
/// identifies the choice) and validates it against `model`: the state and row counts match, every state with
/// choices has exactly one entry, every state and action exists, probabilities are in [0, 1] and sum to 1 within
/// 1e-9 per state, and, when `name` is given, the names match. Throws InputError naming `source`, the JSON key
/// and the problem.
Policy parsePolicyJson(std::string_view text, const SparseModel& model, const std::string& source,
                       const StateNameFn& name = {});
/// Reads and parses the file (see parsePolicyJson).
Policy readPolicyJson(const std::filesystem::path& path, const SparseModel& model, const StateNameFn& name = {});

/// Parses a policy CSV (as written by writePolicyCsv: the header, then one row per state with choices) and
/// validates it against `model` as parsePolicyJson does, except that the file has no state and row counts; a name
/// equal to the state's number (what the writer writes without names) is not checked. Throws InputError naming
/// `source`, the line and the column.
Policy parsePolicyCsv(std::string_view text, const SparseModel& model, const std::string& source,
                      const StateNameFn& name = {});
/// Reads and parses the file (see parsePolicyCsv).
Policy readPolicyCsv(const std::filesystem::path& path, const SparseModel& model, const StateNameFn& name = {});

}  // namespace poplar::planner
