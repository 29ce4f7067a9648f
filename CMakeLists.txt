cmake_minimum_required(VERSION 3.25)
# C is enabled because PCL's Debian CMake config needs MPI's C component (see io/).
project(solepath VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(Threads REQUIRED)

# Warnings for our own targets only (third-party headers are included as SYSTEM).
add_library(solepath_warnings INTERFACE)
target_compile_options(solepath_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow)

include(CTest)
enable_testing()

add_subdirectory(kinematics)
add_subdirectory(geometry)
add_subdirectory(io)
add_subdirectory(pipeline)
if(BUILD_TESTING)
  add_subdirectory(tests)
endif()
# libFuzzer targets (clang only; tests/fuzz/run.sh builds and runs them). Not part of `./solepath test`.
option(SOLEPATH_FUZZ "Build the libFuzzer targets in tests/fuzz/ (clang only)" OFF)
if(SOLEPATH_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
# Benchmarks (bench/README.md) are not part of `./solepath test`.
option(SOLEPATH_BUILD_BENCH "Build the Google Benchmark targets in bench/" OFF)
if(SOLEPATH_BUILD_BENCH AND EXISTS ${PROJECT_SOURCE_DIR}/bench/CMakeLists.txt)
  add_subdirectory(bench)
endif()
