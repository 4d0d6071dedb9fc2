# questions/: the library of registered functions (see DESIGN.md); depends on core only.
horde_glob_sources(HORDE_QUESTIONS_SOURCES ${CMAKE_CURRENT_SOURCE_DIR})
if(HORDE_QUESTIONS_SOURCES)
  add_library(horde_questions STATIC ${HORDE_QUESTIONS_SOURCES})
  target_link_libraries(horde_questions PUBLIC horde_core)
endif()
