# bench/: Google Benchmark programs, one per file bench/<name>_bench.cpp, run by hand
# (results and commands in docs/PERFORMANCE.md); never part of ctest.
file(GLOB HORDE_BENCHES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_bench.cpp)
foreach(src ${HORDE_BENCHES})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE horde_core benchmark::benchmark)
endforeach()
if(TARGET soccer_bench)
  target_link_libraries(soccer_bench PRIVATE horde_soccer)
endif()
if(TARGET dsl_bench)
  target_link_libraries(dsl_bench PRIVATE horde_dsl)
endif()
