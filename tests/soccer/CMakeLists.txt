# tests/soccer/: one executable per *_test.cpp, linked to the simulator library.
horde_add_tests(soccer ${CMAKE_CURRENT_SOURCE_DIR} horde_soccer)

# The match program: a short series prints W/D/L and the goal difference; a bad key is an
# error (exit status 2) that names the key.
if(TARGET horde-soccer-match)
  add_test(NAME horde-soccer-match.series
           COMMAND horde-soccer-match configs/soccer/match_3v3.yaml right=swarm games=2 seed=1
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(horde-soccer-match.series PROPERTIES LABELS soccer
    PASS_REGULAR_EXPRESSION "hand_tuned vs swarm, 3v3, seed 1, games 0..1\nW/D/L [0-9]+/[0-9]+/[0-9]+  goal difference [-+][0-9.]+ \\+- [0-9.]+")
  add_test(NAME horde-soccer-match.bad-key
           COMMAND sh -c "out=$($<TARGET_FILE:horde-soccer-match> games=2 teamsize=3 2>&1); code=$?; echo \"$out\"; test $code -eq 2")
  set_tests_properties(horde-soccer-match.bad-key PROPERTIES LABELS soccer
    PASS_REGULAR_EXPRESSION "horde-soccer-match: override 'teamsize=3': unknown key 'teamsize'")
endif()
