# tests/robustness/: every hostile input and fault of issue 23 as a case folder (cases/NAME/
# with its files and case.txt: arguments, exit status, expected message), run through the
# real horde binary by run_cases.sh, each under a timeout and a 3 GiB address-space limit,
# so that a crash, a hang or a memory bomb fails the test instead of the machine.
add_test(NAME robustness.cases
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/run_cases.sh $<TARGET_FILE:horde> ${CMAKE_CURRENT_SOURCE_DIR}/cases)
set_tests_properties(robustness.cases PROPERTIES TIMEOUT 240 LABELS apps)
