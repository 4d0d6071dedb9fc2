# End-to-end tests of the `horde` program: they run the real binary on shipped configs and
# on bad input, and read what it wrote; or (shipped_configs_test) load and run shipped configs
# through the program's own library, horde_app, to check the learned weights.
file(GLOB HORDE_APP_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
foreach(src ${HORDE_APP_TESTS})
  get_filename_component(stem ${src} NAME_WE)
  add_executable(${stem} ${src})
  target_link_libraries(${stem} PRIVATE horde_app GTest::gtest GTest::gtest_main)
  target_compile_definitions(${stem} PRIVATE HORDE_BINARY="$<TARGET_FILE:horde>"
                                             HORDE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  add_dependencies(${stem} horde)
  gtest_discover_tests(${stem} PROPERTIES LABELS apps DISCOVERY_TIMEOUT 60 WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
endforeach()
