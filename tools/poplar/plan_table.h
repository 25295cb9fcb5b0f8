#pragma once
// What `poplar plan` prints about the policies it computed: a summary (the default) or every policy as a row.

#include <string>

#include "poplar/solve/plan.h"

namespace poplar::cli {

/// The counts of policies (and the paper's check on the random ones), the front's size and gap, the --weights
/// policies as rows, and the policy of highest value for each objective (a front vertex when the front was
/// computed, else any planned policy; none for an objective the front found constant). `table` "all": every policy as a
/// row instead (weights, random, vertices).
void printPolicies(const planner::Plan& plan, const std::string& table);

}  // namespace poplar::cli
