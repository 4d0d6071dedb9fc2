# soccer/: the 2D soccer simulator (SOCCER.md); depends on core only.
horde_glob_sources(HORDE_SOCCER_SOURCES ${CMAKE_CURRENT_SOURCE_DIR})
if(HORDE_SOCCER_SOURCES)
  add_library(horde_soccer STATIC ${HORDE_SOCCER_SOURCES})
  target_link_libraries(horde_soccer PUBLIC horde_core)
endif()
