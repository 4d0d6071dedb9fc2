# tests/soccer/: one executable per *_test.cpp, linked to the simulator library.
horde_add_tests(soccer ${CMAKE_CURRENT_SOURCE_DIR} horde_soccer)

# The match program reads soccer_roles configs through the horde loader: a short series prints
# W/D/L and the goal difference; a bad key is a located error (exit status 2) that names it.
if(TARGET horde-soccer-match)
  add_test(NAME horde-soccer-match.series
           COMMAND horde-soccer-match configs/soccer/hand_tuned_3v3.yaml environment.opponents=swarm environment.games=2
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(horde-soccer-match.series PROPERTIES LABELS soccer
    PASS_REGULAR_EXPRESSION "hand_tuned vs swarm, 3v3, seed 1, games 0..1\nW/D/L [0-9]+/[0-9]+/[0-9]+  goal difference [-+][0-9.]+ \\+- [0-9.]+")
  add_test(NAME horde-soccer-match.bad-key
           COMMAND sh -c "out=$($<TARGET_FILE:horde-soccer-match> configs/soccer/hand_tuned_3v3.yaml environment.teamsize=3 2>&1); code=$?; echo \"$out\"; test $code -eq 2"
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(horde-soccer-match.bad-key PROPERTIES LABELS soccer
    PASS_REGULAR_EXPRESSION "override #1 `environment.teamsize=3`: error: environment.teamsize")
  add_test(NAME horde-soccer-match.learner-refused
           COMMAND sh -c "out=$($<TARGET_FILE:horde-soccer-match> configs/soccer/greedy_gq_3v3.yaml 2>&1); code=$?; echo \"$out\"; test $code -eq 2"
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(horde-soccer-match.learner-refused PROPERTIES LABELS soccer
    PASS_REGULAR_EXPRESSION "the team learns \\(environment.team: learner\\): play it with `horde run`")
endif()
