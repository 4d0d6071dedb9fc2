cmake_minimum_required(VERSION 3.25)
project(Horde VERSION 0.1 LANGUAGES CXX)

# Release unless the user asks otherwise: learning runs are long and -O0 is 20x slower.
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(HORDE_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(HORDE_NATIVE "Tune for this machine's CPU (-march=native)" OFF)
option(HORDE_BUILD_BENCH "Build the Google Benchmark programs" ON)
option(HORDE_CORE_ONLY "Build only core/ and its tests (used by the sanitizer CI job)" OFF)

add_compile_options(-Wall -Wextra -Wpedantic)
if(HORDE_NATIVE)
  add_compile_options(-march=native)
endif()
if(HORDE_SANITIZE)
  # -O1 keeps the learning tests fast enough under ASan while keeping line info.
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all -O1 -g)
  add_link_options(-fsanitize=address,undefined)
endif()

include(cmake/HordeTargets.cmake)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(Threads REQUIRED)

enable_testing()
find_package(GTest REQUIRED)
include(GoogleTest)

add_subdirectory(core)
if(NOT HORDE_CORE_ONLY)
  add_subdirectory(questions)
  add_subdirectory(answers)
  add_subdirectory(dsl)
  add_subdirectory(soccer)
  add_subdirectory(apps)
  add_subdirectory(python)  # `import horde`, when pybind11 and the Python headers are found
  if(HORDE_BUILD_BENCH)
    find_package(benchmark REQUIRED)
    add_subdirectory(bench)
  endif()
endif()
add_subdirectory(tests)
