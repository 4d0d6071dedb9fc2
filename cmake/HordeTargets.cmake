# Small helpers so that adding a source or a test file needs no CMake edit:
# every folder globs its own sources (CONFIGURE_DEPENDS re-globs on build).

# horde_glob_sources(VAR DIR): all .cpp files below DIR, sorted for stable builds.
function(horde_glob_sources var dir)
  file(GLOB_RECURSE found CONFIGURE_DEPENDS "${dir}/*.cpp")
  list(SORT found)
  set(${var} ${found} PARENT_SCOPE)
endfunction()

# horde_add_tests(NAME DIR LIBS...): one GoogleTest executable NAME from DIR/*_test.cpp,
# each test registered with ctest under the label NAME.
function(horde_add_tests name dir)
  file(GLOB found CONFIGURE_DEPENDS "${dir}/*_test.cpp")
  list(SORT found)
  if(NOT found)
    return()
  endif()
  add_executable(${name} ${found})
  target_link_libraries(${name} PRIVATE ${ARGN} GTest::gtest GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
  gtest_discover_tests(${name} PROPERTIES LABELS ${name} DISCOVERY_TIMEOUT 60
                       WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
endfunction()
