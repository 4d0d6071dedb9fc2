# answers/: the library of registered functions (see DESIGN.md); depends on core only.
horde_glob_sources(HORDE_ANSWERS_SOURCES ${CMAKE_CURRENT_SOURCE_DIR})
if(HORDE_ANSWERS_SOURCES)
  add_library(horde_answers STATIC ${HORDE_ANSWERS_SOURCES})
  target_link_libraries(horde_answers PUBLIC horde_core)
endif()
