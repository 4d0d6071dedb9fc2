# dsl/: YAML and Lua loading, overrides, validation, compiling a spec into a runtime Horde.
find_package(yaml-cpp REQUIRED)
find_package(PkgConfig REQUIRED)
# Debian ships several Lua versions side by side; ask for 5.4 by its pkg-config name.
pkg_check_modules(LUA54 REQUIRED IMPORTED_TARGET lua5.4>=5.4)

horde_glob_sources(HORDE_DSL_SOURCES ${CMAKE_CURRENT_SOURCE_DIR})
if(HORDE_DSL_SOURCES)
  add_library(horde_dsl STATIC ${HORDE_DSL_SOURCES})
  # questions/ and answers/ provide the built-in function tables (standard_registries.cpp).
  target_link_libraries(horde_dsl PUBLIC horde_questions horde_answers horde_core yaml-cpp PkgConfig::LUA54)
endif()
