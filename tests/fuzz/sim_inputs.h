#pragma once
// How one fuzz input is fed to the scenario parser; shared by tests/fuzz/fuzz_scenario.cpp and the regression test
// tests/garden/test_fuzz_regressions.cpp (see planner_inputs.h for the contract: only InputError may escape).

#include <string>
#include <string_view>

#include "poplar/garden/scenario.h"

namespace poplar::fuzz {

/// Scenario YAML text, as if read from "fuzz/scenario.yaml" (relative preferences resolve against "fuzz/").
inline void feedScenario(std::string_view input) { sim::parseScenario(std::string(input), "fuzz/scenario.yaml"); }

}  // namespace poplar::fuzz
