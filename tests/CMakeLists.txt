# One executable per folder of tests/: core_tests links the double build of core/ (exact
# hand-computed checks), core_f32_tests the float32 build that users run.
horde_add_tests(core_tests ${CMAKE_CURRENT_SOURCE_DIR}/core horde_core_f64)
horde_add_tests(core_f32_tests ${CMAKE_CURRENT_SOURCE_DIR}/core_f32 horde_core)
if(NOT HORDE_CORE_ONLY)
  foreach(dir IN ITEMS dsl soccer apps)
    if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
      add_subdirectory(${dir})
    endif()
  endforeach()
endif()
