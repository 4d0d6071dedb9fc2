# core/ is built twice from the same sources: float32 weights (the product) and double
# (HORDE_REAL_DOUBLE) so that tests can check hand-computed updates to 1e-12.
horde_glob_sources(HORDE_CORE_SOURCES ${CMAKE_CURRENT_SOURCE_DIR})

foreach(variant horde_core horde_core_f64)
  add_library(${variant} STATIC ${HORDE_CORE_SOURCES})
  target_include_directories(${variant} PUBLIC ${PROJECT_SOURCE_DIR})
  target_link_libraries(${variant} PUBLIC Eigen3::Eigen Threads::Threads)
endforeach()
target_compile_definitions(horde_core_f64 PUBLIC HORDE_REAL_DOUBLE=1)
