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

# Position-independent code, so that the installed static libraries can go into a shared object.
# -fno-semantic-interposition keeps calls inside a library inlinable as without -fPIC (the
# code is never interposed), so the hot paths compile as before.
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
add_compile_options(-fno-semantic-interposition)

# Tests and benchmarks build only when Horde is the top-level project (not inside another
# project's add_subdirectory or FetchContent), and BUILD_TESTING=OFF skips them as well.
option(BUILD_TESTING "Build the tests (and, with HORDE_BUILD_BENCH, the benchmarks)" ON)
if(PROJECT_IS_TOP_LEVEL AND BUILD_TESTING)
  set(HORDE_TESTS ON)
else()
  set(HORDE_TESTS OFF)
endif()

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

include(GNUInstallDirs)
include(cmake/HordeTargets.cmake)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(Threads REQUIRED)

if(HORDE_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
endif()

add_subdirectory(core)
if(NOT HORDE_CORE_ONLY)
  add_subdirectory(questions)
  add_subdirectory(answers)
  add_subdirectory(dsl)
  add_subdirectory(soccer)
  add_subdirectory(apps)
  add_subdirectory(python)  # `import horde`, when pybind11 and the Python headers are found
  if(HORDE_TESTS AND HORDE_BUILD_BENCH)
    find_package(benchmark REQUIRED)
    add_subdirectory(bench)
  endif()
endif()
if(HORDE_TESTS)
  add_subdirectory(tests)
endif()

# cmake --install: programs, libraries, headers, configs, man page, bash completion and the
# CMake package (find_package(Horde)).
include(cmake/HordeInstall.cmake)
