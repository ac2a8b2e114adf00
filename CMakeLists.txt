cmake_minimum_required(VERSION 3.25)
project(cuik VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo)
endif()

option(CUIK_BUILD_TESTS "Build the GoogleTest suite" ON)
option(CUIK_BUILD_BENCH "Build the benchmark programs" ON)
option(CUIK_BUILD_FUZZERS "Build the libFuzzer targets (clang only; tests/fuzz/run_fuzzers.sh)" OFF)

# Interval arithmetic relies on IEEE semantics: no fast-math, no contraction of a*b+c into an FMA
# whose rounding we did not account for.
add_compile_options(-Wall -Wextra -Wpedantic -ffp-contract=off -fno-fast-math)

find_package(Threads REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(spdlog REQUIRED)
find_package(fmt REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)

find_package(Protobuf REQUIRED)
find_package(gRPC CONFIG REQUIRED)
find_package(SQLite3 REQUIRED)
find_package(OpenSSL REQUIRED)
find_package(fcl CONFIG REQUIRED)  # collision checking (collide/)
find_package(PkgConfig REQUIRED)
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)  # PNG plots (plot/)
# The coordinator allocates many small protobuf and tree objects across its handler threads;
# jemalloc avoids glibc malloc's consolidation cost there (server/CMakeLists.txt).
pkg_check_modules(JEMALLOC REQUIRED IMPORTED_TARGET jemalloc)

find_path(GLPK_INCLUDE_DIR glpk.h REQUIRED)
find_library(GLPK_LIBRARY glpk REQUIRED)
add_library(glpk::glpk UNKNOWN IMPORTED)
set_target_properties(glpk::glpk PROPERTIES
  IMPORTED_LOCATION "${GLPK_LIBRARY}"
  INTERFACE_INCLUDE_DIRECTORIES "${GLPK_INCLUDE_DIR}")

add_subdirectory(common)
add_subdirectory(proto)
add_subdirectory(server)
add_subdirectory(worker)
add_subdirectory(client)

if(CUIK_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()

if(CUIK_BUILD_FUZZERS)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "CUIK_BUILD_FUZZERS needs clang (libFuzzer)")
  endif()
  add_subdirectory(tests/fuzz)
endif()
