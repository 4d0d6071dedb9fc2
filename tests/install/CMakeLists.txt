# A program outside the Horde tree, built against an installed Horde (find_package), as a
# user's project would be. tests/install/install_test.sh configures it after
# `cmake --install --prefix` and runs it; with HORDE_TEST_MISMATCH=ON it builds a file
# compiled for double Real against the float Horde::core instead, which must not link.
cmake_minimum_required(VERSION 3.25)
project(HordeConsumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

option(HORDE_TEST_MISMATCH "Build the float/double mismatch program instead (it must fail to link)" OFF)
find_package(Horde 0.1 REQUIRED)
message(STATUS "Horde ${Horde_VERSION}, Real = ${Horde_REAL}")

if(HORDE_TEST_MISMATCH)
  add_executable(mismatch mismatch.cpp)
  target_compile_definitions(mismatch PRIVATE HORDE_REAL_DOUBLE=1)
  target_link_libraries(mismatch PRIVATE Horde::core)
else()
  add_executable(consumer consumer.cpp)
  target_link_libraries(consumer PRIVATE Horde::app)
endif()
