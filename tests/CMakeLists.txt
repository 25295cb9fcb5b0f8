find_package(Catch2 REQUIRED)
include(Catch)
# One Catch2 executable per library (tests/<lib>/ tests poplar::<lib>), then the command-line tools'.
add_subdirectory(base)
add_subdirectory(automata)
add_subdirectory(prefs)
add_subdirectory(product)
add_subdirectory(solve)
add_subdirectory(io)
add_subdirectory(rollout)
add_subdirectory(garden)
add_subdirectory(render)
add_subdirectory(stats)
add_subdirectory(validation)
add_subdirectory(regression)
add_subdirectory(plot)
add_subdirectory(mpi)
add_subdirectory(cli)
add_subdirectory(layering)  # last: it lists every target defined before it

# The scenario regression suite (docs/regression.md): every scenario of scenarios/ against its `expect:` section,
# with JUnit XML and JSON in the build folder for CI dashboards. About 20 s on 2 idle cores; the timeout is generous
# for a loaded machine.
add_test(NAME "regress: scenarios/"
         COMMAND poplar -q regress ${PROJECT_SOURCE_DIR}/scenarios --junit ${CMAKE_BINARY_DIR}/regress/junit.xml
                 --json ${CMAKE_BINARY_DIR}/regress/regress.json)
# Through the CLI: a copy of the tiny garden with a changed expected number exits with 1 and names the check; one
# with a bad verdict exits with 2 and names file, line and key.
set(POPLAR_REGRESS_SCRATCH ${CMAKE_CURRENT_BINARY_DIR}/regress-perturbed)
add_test(NAME "regress: a perturbed copy fails with exit code 1"
         COMMAND sh -c [=[mkdir -p "$2" && cp "$3/garden.pdfa.yaml" "$2/" &&
                          sed 's/p3: 0.75/p3: 0.7/' "$3/garden-tiny.yaml" > "$2/changed.yaml" &&
                          { "$1" -q regress "$2/changed.yaml" > "$2/changed.txt"; test $? -eq 1; } &&
                          grep -E 'changed.yaml:[0-9]+: expect.policies\[0\].outcomes: p3 expected 0.7, got 0.75' "$2/changed.txt"]=]
                 sh $<TARGET_FILE:poplar> ${POPLAR_REGRESS_SCRATCH}-1 ${PROJECT_SOURCE_DIR}/scenarios)
add_test(NAME "regress: a bad expectation fails with exit code 2"
         COMMAND sh -c [=[mkdir -p "$2" && cp "$3/garden.pdfa.yaml" "$2/" &&
                          sed 's/verdict: PASS/verdict: MAYBE/' "$3/garden-tiny.yaml" > "$2/bad.yaml" &&
                          { "$1" -q regress "$2/bad.yaml" 2> "$2/bad.txt"; test $? -eq 2; } &&
                          grep -E 'bad.yaml:[0-9]+: expect.validation\[0\].verdict: expected PASS or FAIL' "$2/bad.txt"]=]
                 sh $<TARGET_FILE:poplar> ${POPLAR_REGRESS_SCRATCH}-2 ${PROJECT_SOURCE_DIR}/scenarios)
# --slow on a folder with a copy of the tiny garden and one marked slow: by default and with `skip` the slow one is
# reported skipped; `only` runs it and skips the other; a bad --slow value and a bad mark exit with 2.
add_test(NAME "regress: --slow chooses the scenarios marked slow"
         COMMAND sh -c [=[mkdir -p "$2" && cp "$3/garden.pdfa.yaml" "$3/garden-tiny.yaml" "$2/" &&
                          sed 's/^expect:$/expect:\n  slow: true/' "$3/garden-tiny.yaml" > "$2/slow.yaml" &&
                          "$1" regress "$2" > "$2/default.txt" &&
                          grep -F "slow ($2/slow.yaml): skipped (slow; --slow include to run)" "$2/default.txt" &&
                          grep -F "PASS: 0 of 10 checks failed in 1 scenario file; 1 skipped" "$2/default.txt" &&
                          "$1" regress --slow only "$2" > "$2/only.txt" &&
                          grep -F "garden-tiny ($2/garden-tiny.yaml): skipped (not slow; --slow only runs the slow scenarios)" "$2/only.txt" &&
                          grep -F "PASS: 0 of 10 checks failed in 1 scenario file; 1 skipped" "$2/only.txt"]=]
                 sh $<TARGET_FILE:poplar> ${POPLAR_REGRESS_SCRATCH}-3 ${PROJECT_SOURCE_DIR}/scenarios)
add_test(NAME "regress: a bad --slow value or slow mark fails with exit code 2"
         COMMAND sh -c [=[mkdir -p "$2" && cp "$3/garden.pdfa.yaml" "$2/" &&
                          { "$1" regress --slow sometimes "$3/garden-tiny.yaml" 2> "$2/flag.txt"; test $? -eq 2; } &&
                          grep -F -- "--slow: sometimes not in {skip,include,only}" "$2/flag.txt" &&
                          sed 's/^expect:$/expect:\n  slow: maybe/' "$3/garden-tiny.yaml" > "$2/bad.yaml" &&
                          { "$1" regress "$2" 2> "$2/mark.txt"; test $? -eq 2; } &&
                          grep -E 'bad.yaml:[0-9]+: expect.slow: expected true or false' "$2/mark.txt"]=]
                 sh $<TARGET_FILE:poplar> ${POPLAR_REGRESS_SCRATCH}-4 ${PROJECT_SOURCE_DIR}/scenarios)
set_tests_properties("regress: scenarios/" "regress: a perturbed copy fails with exit code 1"
                     "regress: a bad expectation fails with exit code 2"
                     "regress: --slow chooses the scenarios marked slow"
                     "regress: a bad --slow value or slow mark fails with exit code 2"
                     PROPERTIES TIMEOUT 900 LABELS regress)
# The scenarios marked slow (`expect.slow: true`; garden-32: about 1.5 minutes and 5 GB) are outside the default
# suite: configure with -DPOPLAR_SLOW_TESTS=ON and run `ctest -L slow`.
option(POPLAR_SLOW_TESTS "Register the regression of the scenarios marked slow (poplar regress --slow only)" OFF)
if(POPLAR_SLOW_TESTS)
    add_test(NAME "regress: slow scenarios" COMMAND poplar -q regress --slow only ${PROJECT_SOURCE_DIR}/scenarios)
    set_tests_properties("regress: slow scenarios" PROPERTIES TIMEOUT 1800 LABELS "regress;slow")
endif()
