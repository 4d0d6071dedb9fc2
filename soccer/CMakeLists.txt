# soccer/: the 2D soccer simulator (SOCCER.md) and its role-assignment environment; depends on
# core only (its parameters are read by the DSL through soccer_roles' parameter specification).
horde_glob_sources(HORDE_SOCCER_SOURCES ${CMAKE_CURRENT_SOURCE_DIR})
add_library(horde_soccer STATIC ${HORDE_SOCCER_SOURCES})
target_link_libraries(horde_soccer PUBLIC horde_core)
# Same seed -> same bits on every x86-64 build, even with -march=native: no FMA contraction.
target_compile_options(horde_soccer PRIVATE -ffp-contract=off)
