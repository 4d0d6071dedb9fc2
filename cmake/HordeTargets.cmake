# Small helpers so that adding a source or a test file needs no CMake edit:
# every folder globs its own sources (CONFIGURE_DEPENDS re-globs on build).

# horde_glob_sources(VAR DIR): all .cpp files below DIR, sorted for stable builds.
function(horde_glob_sources var dir)
  file(GLOB_RECURSE found CONFIGURE_DEPENDS "${dir}/*.cpp")
  list(SORT found)
  set(${var} ${found} PARENT_SCOPE)
endfunction()

# horde_add_tests(LABEL DIR LIBS...): one GoogleTest executable per DIR/*_test.cpp (so each unit
# builds and links on its own), named <stem> or <stem>_<LABEL suffix>, each test case registered
# with ctest under the label LABEL.
function(horde_add_tests label dir)
  file(GLOB found CONFIGURE_DEPENDS "${dir}/*_test.cpp")
  list(SORT found)
  foreach(src ${found})
    get_filename_component(stem ${src} NAME_WE)
    set(target ${stem})
    if(TARGET ${target})
      set(target ${stem}_${label})
    endif()
    add_executable(${target} ${src})
    target_link_libraries(${target} PRIVATE ${ARGN} GTest::gtest GTest::gmock GTest::gtest_main)
    target_include_directories(${target} PRIVATE ${PROJECT_SOURCE_DIR})
    gtest_discover_tests(${target} PROPERTIES LABELS ${label} DISCOVERY_TIMEOUT 60
                         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  endforeach()
endfunction()
