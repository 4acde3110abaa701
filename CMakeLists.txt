cmake_minimum_required(VERSION 3.25)
project(dcmstress VERSION 0.1.0 LANGUAGES CXX
  DESCRIPTION "Headless stress-test suite for humanoid push and stumble recovery")

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(DCMSTRESS_BUILD_TESTS "Build the Catch2 tests" ON)
option(DCMSTRESS_BUILD_BENCH "Build the Google Benchmark binaries" ON)

add_compile_options(-Wall -Wextra -Wshadow)

# Sanitizer builds (docs/reliability.md): AddressSanitizer and
# UndefinedBehaviorSanitizer for the tests, and the libFuzzer targets (clang).
option(DCMSTRESS_SANITIZE "Build everything with -fsanitize=address,undefined" OFF)
option(DCMSTRESS_FUZZ "Build the libFuzzer targets of fuzz/ (clang; implies the sanitizers)" OFF)
if(DCMSTRESS_SANITIZE OR DCMSTRESS_FUZZ)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()
if(DCMSTRESS_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "DCMSTRESS_FUZZ needs clang (CXX=clang++-14)")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

# Every dependency is a Debian 12 package (scripts/install-deps.sh).
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(PkgConfig REQUIRED)
pkg_check_modules(BULLET REQUIRED IMPORTED_TARGET bullet-float64)   # double precision
pkg_check_modules(URDFDOM REQUIRED IMPORTED_TARGET urdfdom)
find_package(CLI11 REQUIRED)
find_package(tomlplusplus REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
# Optional: the MPI executor of `dcmstress run` (OpenMPI, libopenmpi-dev); the
# C API only, not the deprecated C++ bindings.
option(DCMSTRESS_WITH_MPI "Build the MPI executor of dcmstress run if MPI is found" ON)
if(DCMSTRESS_WITH_MPI)
  set(MPI_CXX_SKIP_MPICXX ON)
  find_package(MPI COMPONENTS CXX)
endif()
if(MPI_CXX_FOUND)
  message(STATUS "dcmstress run: MPI executor on (${MPIEXEC_EXECUTABLE})")
else()
  message(STATUS "dcmstress run: no MPI executor (MPI not found or DCMSTRESS_WITH_MPI=OFF)")
endif()

include(cmake/dcmstress_helpers.cmake)

# Layers, in dependency order; each lib's CMakeLists states what it may link.
add_subdirectory(lib/common)
add_subdirectory(lib/dcm)
add_subdirectory(lib/qp)
add_subdirectory(lib/model)
add_subdirectory(lib/mesh)
add_subdirectory(lib/sim)
add_subdirectory(lib/control)
add_subdirectory(lib/io)
add_subdirectory(lib/stats)
add_subdirectory(lib/robot)
add_subdirectory(lib/episode)
add_subdirectory(lib/executor)
add_subdirectory(lib/campaign)
add_subdirectory(lib/maxpush)
add_subdirectory(lib/check)
add_subdirectory(apps/dcmstress)

if(DCMSTRESS_BUILD_TESTS)
  find_package(Catch2 2 REQUIRED)
  enable_testing()
  add_subdirectory(tests)
endif()

if(DCMSTRESS_FUZZ)
  enable_testing()
  add_subdirectory(fuzz)
endif()

if(DCMSTRESS_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()
