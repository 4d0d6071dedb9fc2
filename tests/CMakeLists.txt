# One executable per test file. tests/core/ links the double build of core/ (exact
# hand-computed checks); tests/core_f32/ the float32 build that users run.
horde_add_tests(core ${CMAKE_CURRENT_SOURCE_DIR}/core horde_core_f64)
horde_add_tests(core_f32 ${CMAKE_CURRENT_SOURCE_DIR}/core_f32 horde_core)
if(NOT HORDE_CORE_ONLY)
  foreach(dir IN ITEMS questions answers registries dsl soccer apps robustness)
    if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
      add_subdirectory(${dir})
    endif()
  endforeach()
  # scripts/bench_targets.awk on fixed benchmark output: its table, exit statuses and messages.
  add_test(NAME scripts.bench_targets COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/scripts/bench_targets_test.sh)
  # scripts/experiments.py (docs/EXPERIMENTS.md's table and plots) on a hand-made grid folder.
  add_test(NAME scripts.experiments
           COMMAND /usr/bin/python3 -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/scripts/experiments_test.py)
  set_tests_properties(scripts.experiments PROPERTIES LABELS apps TIMEOUT 120)
  # scripts/role_effects.py (one decision's effect, docs/EXPERIMENTS.md) on hand-made recordings;
  # it reads them with the horde Python package, built when pybind11 is found.
  if(TARGET _horde)
    add_test(NAME scripts.role_effects
             COMMAND ${CMAKE_COMMAND} -E env PYTHONPATH=${PROJECT_BINARY_DIR}/python PYTHONDONTWRITEBYTECODE=1
                     /usr/bin/python3 -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/scripts/role_effects_test.py)
    set_tests_properties(scripts.role_effects PROPERTIES LABELS apps TIMEOUT 120)
  endif()
  # scripts/horde-completion.bash: completing real command lines in bash (COMP_WORDS, compgen).
  add_test(NAME scripts.completion COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/scripts/completion_test.sh
                                           $<TARGET_FILE:horde> ${PROJECT_SOURCE_DIR})
  set_tests_properties(scripts.completion PROPERTIES LABELS apps)
  # scripts/slurm_sweep.sh on a real one-node Slurm cluster started (and stopped) by the test;
  # skipped (exit 77) where Slurm cannot be installed or HORDE_SKIP_SLURM is set.
  add_test(NAME scripts.slurm_sweep COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/scripts/slurm_sweep_test.sh $<TARGET_FILE:horde>)
  set_tests_properties(scripts.slurm_sweep PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 180 LABELS apps)
endif()

# The installed package: cmake --install into build/install-test, then tests/install/ built
# against it with find_package(Horde) and run (about 5 s with ccache, 10 s without, loaded:
# two small programs compiled).
if(NOT HORDE_CORE_ONLY)
  add_test(NAME install.find_package
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/install/install_test.sh ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR})
  set_tests_properties(install.find_package PROPERTIES LABELS apps TIMEOUT 300)
endif()

# The docs work as written: every command of README.md, docs/TUTORIAL.md, dsl/README.md and
# soccer/README.md, run from a fresh project-root folder (about a minute).
if(NOT HORDE_CORE_ONLY)
  add_test(NAME docs.commands
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/docs/doc_commands_test.sh ${PROJECT_SOURCE_DIR}
                   $<TARGET_FILE:horde> $<TARGET_FILE:horde-soccer-match>)
  set_tests_properties(docs.commands PROPERTIES LABELS apps TIMEOUT 300)
  # ... and that test can fail: every defect of tests/docs/data/broken.md is reported.
  add_test(NAME docs.commands_report_defects
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/docs/doc_commands_failures_test.sh ${PROJECT_SOURCE_DIR}
                   $<TARGET_FILE:horde> $<TARGET_FILE:horde-soccer-match>)
  set_tests_properties(docs.commands_report_defects PROPERTIES LABELS apps)
endif()
