# dsl/: YAML and Lua loading, overrides, validation, compiling a spec into a runtime Horde.
horde_glob_sources(HORDE_DSL_SOURCES ${CMAKE_CURRENT_SOURCE_DIR})
if(HORDE_DSL_SOURCES)
  add_library(horde_dsl STATIC ${HORDE_DSL_SOURCES})
  target_link_libraries(horde_dsl PUBLIC horde_core)
endif()
