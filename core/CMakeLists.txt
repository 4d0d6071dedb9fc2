# core/ is built twice from the same sources: float32 weights (the product) and double
# (HORDE_REAL_DOUBLE) so that tests can check hand-computed updates to 1e-12.
horde_glob_sources(HORDE_CORE_SOURCES ${CMAKE_CURRENT_SOURCE_DIR})

foreach(variant horde_core horde_core_f64)
  add_library(${variant} STATIC ${HORDE_CORE_SOURCES})
  # Sources include "core/...", "dsl/..." from the project root; installed, from include/horde.
  target_include_directories(${variant} PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
                                               $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/horde>)
  target_link_libraries(${variant} PUBLIC Eigen3::Eigen Threads::Threads)
endforeach()
target_compile_definitions(horde_core_f64 PUBLIC HORDE_REAL_DOUBLE=1)
