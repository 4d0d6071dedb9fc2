# apps/: command-line programs.
#
# apps/examples/<stem>.cpp: one small self-contained program each, built as
# horde-example-<stem with '_' replaced by '-'> (mountain_car.cpp -> horde-example-mountain-car)
# and linked to the float32 core, as users run it. Adding a file needs no CMake edit.
file(GLOB HORDE_EXAMPLE_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/examples/*.cpp")
list(SORT HORDE_EXAMPLE_SOURCES)
foreach(src ${HORDE_EXAMPLE_SOURCES})
  get_filename_component(stem ${src} NAME_WE)
  string(REPLACE "_" "-" name "horde-example-${stem}")
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE horde_core)
endforeach()

# apps/soccer_match: plays series of soccer games between named teams (soccer/), prints
# W/D/L and goal difference, writes logs, SVG pictures and HTML replays, runs the calibration.
add_executable(horde-soccer-match soccer_match/main.cpp)
target_link_libraries(horde-soccer-match PRIVATE horde_app)

# Smoke tests of the examples' command lines (label "apps"): a short run prints its episodes
# and summary; a bad flag exits with status 2 and the usage line.
if(HORDE_TESTS AND TARGET horde-example-mountain-car)
  add_test(NAME horde-example-mountain-car.runs COMMAND horde-example-mountain-car --episodes 3 --seed 2)
  set_tests_properties(horde-example-mountain-car.runs PROPERTIES LABELS apps
    PASS_REGULAR_EXPRESSION "episode 3: [0-9]+ steps.*summary: 3 episodes")
  add_test(NAME horde-example-mountain-car.bad-flag
    COMMAND sh -c "out=$($<TARGET_FILE:horde-example-mountain-car> --episodes many 2>&1); code=$?; echo \"$out\"; test $code -eq 2"
  )
  set_tests_properties(horde-example-mountain-car.bad-flag PROPERTIES LABELS apps
    PASS_REGULAR_EXPRESSION "--episodes: expected an integer >= 1, got: many\nusage: horde-example-mountain-car")
endif()

# apps/horde: the `horde` program (its subcommands: the table in apps/horde/commands.cpp). A build-time step
# records the git commit and dirty flag for run records (meta.json).
set(HORDE_BUILD_INFO ${CMAKE_CURRENT_BINARY_DIR}/horde_build_info.cpp)
add_custom_target(horde_build_info
  COMMAND ${CMAKE_COMMAND} -DSRC=${PROJECT_SOURCE_DIR} -DOUT=${HORDE_BUILD_INFO} -P ${PROJECT_SOURCE_DIR}/cmake/WriteBuildInfo.cmake
  BYPRODUCTS ${HORDE_BUILD_INFO}
  COMMENT "Recording the git commit for run records")
file(GLOB HORDE_APP_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/horde/*.cpp")
list(FILTER HORDE_APP_SOURCES EXCLUDE REGEX "/main\\.cpp$")
add_library(horde_app STATIC ${HORDE_APP_SOURCES} ${HORDE_BUILD_INFO})
add_dependencies(horde_app horde_build_info)
target_compile_definitions(horde_app PRIVATE HORDE_BUILD_TYPE="${CMAKE_BUILD_TYPE}" HORDE_VERSION="${PROJECT_VERSION}")
find_package(nlohmann_json 3 REQUIRED)
find_package(SQLite3 REQUIRED)
target_link_libraries(horde_app PUBLIC horde_dsl horde_soccer nlohmann_json::nlohmann_json SQLite::SQLite3)
add_executable(horde horde/main.cpp)
target_link_libraries(horde PRIVATE horde_app)
