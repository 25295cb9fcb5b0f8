# The CLI on bad input: exit codes, messages, no partial outputs (bad_input.sh; docs/robustness.md).
add_test(NAME "cli: bad input" COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/bad_input.sh $<TARGET_FILE:poplar>
                                       ${PROJECT_SOURCE_DIR} $<IF:$<BOOL:${POPLAR_SANITIZE}>,sanitized,plain>)
set_tests_properties("cli: bad input" PROPERTIES LABELS cli TIMEOUT 1200)

# `poplar compare` on a scenario solved by hand (compare.sh; docs/orders.md).
add_test(NAME "cli: compare" COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/compare.sh $<TARGET_FILE:poplar>
                                     ${PROJECT_SOURCE_DIR})
set_tests_properties("cli: compare" PROPERTIES LABELS cli TIMEOUT 300)

# What `poplar plan` prints: the summary and --table all against plan.json (plan_table.sh).
add_test(NAME "cli: plan table" COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/plan_table.sh $<TARGET_FILE:poplar>
                                        ${PROJECT_SOURCE_DIR})
set_tests_properties("cli: plan table" PROPERTIES LABELS cli TIMEOUT 300)

# The CLI's own parsing functions.
poplar_test(cli SOURCES test_number_list.cpp ${PROJECT_SOURCE_DIR}/tools/poplar/number_list.cpp DEPS poplar::base)
target_include_directories(test_cli PRIVATE ${PROJECT_SOURCE_DIR}/tools/poplar)

# The drawing module: no OpenCV in poplar's libraries, the drawing commands' files, the error without the module
# (drawing_module.sh; docs/architecture.md).
add_test(NAME "cli: drawing module" COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/drawing_module.sh $<TARGET_FILE:poplar>
                                            $<TARGET_FILE:poplar_drawing> ${PROJECT_SOURCE_DIR})
set_tests_properties("cli: drawing module" PROPERTIES LABELS cli TIMEOUT 300)
