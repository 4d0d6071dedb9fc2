# One executable per test file. tests/core/ links the double build of core/ (exact
# hand-computed checks); tests/core_f32/ the float32 build that users run.
horde_add_tests(core ${CMAKE_CURRENT_SOURCE_DIR}/core horde_core_f64)
horde_add_tests(core_f32 ${CMAKE_CURRENT_SOURCE_DIR}/core_f32 horde_core)
if(NOT HORDE_CORE_ONLY)
  foreach(dir IN ITEMS registries dsl soccer apps)
    if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
      add_subdirectory(${dir})
    endif()
  endforeach()
endif()
