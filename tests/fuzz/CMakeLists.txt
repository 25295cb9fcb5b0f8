# libFuzzer targets, one per parser (POPLAR_FUZZ=ON, clang only; see docs/robustness.md). Each is fuzz_target.cpp
# with the parser's feed function; `cmake --build <dir> --target fuzz` builds them all. The sanitizer and coverage
# flags of the whole build are set in cmake/poplar_sanitizers.cmake.
set(POPLAR_FUZZ_TARGETS
    "scenario,sim_inputs.h,feedScenario,poplar::garden"
    "pdfa,planner_inputs.h,feedPdfa,poplar::io"
    "guard,planner_inputs.h,feedGuard,poplar::io"
    "prism,planner_inputs.h,feedPrism,poplar::io"
    "policy,planner_inputs.h,feedPolicy,poplar::io"
    "policy_csv,planner_inputs.h,feedPolicyCsv,poplar::io"
    "prefs_yaml,planner_inputs.h,feedPrefsYaml,poplar::io"
    "prefltlf,planner_inputs.h,feedPrefltlf,poplar::io")

add_custom_target(fuzz)
foreach(entry IN LISTS POPLAR_FUZZ_TARGETS)
    string(REPLACE "," ";" fields "${entry}")
    list(GET fields 0 name)
    list(GET fields 1 header)
    list(GET fields 2 feed)
    list(GET fields 3 library)
    add_executable(fuzz_${name} fuzz_target.cpp)
    target_compile_definitions(fuzz_${name} PRIVATE POPLAR_FUZZ_HEADER="${header}" POPLAR_FUZZ_FEED=${feed})
    target_include_directories(fuzz_${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
    target_link_libraries(fuzz_${name} PRIVATE ${library})
    target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
    add_dependencies(fuzz fuzz_${name})
endforeach()
