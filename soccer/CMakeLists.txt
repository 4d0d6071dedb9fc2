# soccer/: the 2D soccer simulator (SOCCER.md); depends on core only (and yaml-cpp for
# configs/soccer/*.yaml).
find_package(yaml-cpp REQUIRED)
horde_glob_sources(HORDE_SOCCER_SOURCES ${CMAKE_CURRENT_SOURCE_DIR})
add_library(horde_soccer STATIC ${HORDE_SOCCER_SOURCES})
target_link_libraries(horde_soccer PUBLIC horde_core PRIVATE yaml-cpp)
# Same seed -> same bits on every x86-64 build, even with -march=native: no FMA contraction.
target_compile_options(horde_soccer PRIVATE -ffp-contract=off)
