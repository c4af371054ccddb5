cmake_minimum_required(VERSION 3.25)
project(blocksim VERSION 0.1.0 DESCRIPTION "Block-diagram simulation with ADRC blocks" LANGUAGES CXX)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

# A project that adds blocksim as a subdirectory gets the libraries only, unless it asks.
option(BLOCKSIM_WERROR "Treat compiler warnings as errors (CI turns this on)" OFF)
option(BLOCKSIM_BUILD_TESTS "Build the tests" ${PROJECT_IS_TOP_LEVEL})
option(BLOCKSIM_BUILD_BENCH "Build the benchmarks (scripts/build.sh turns this on)" OFF)
set(BLOCKSIM_SANITIZE "" CACHE STRING
    "Sanitizers for every target, as for -fsanitize= (e.g. address,undefined); empty for none")
option(BLOCKSIM_FUZZ "Build the libFuzzer targets of tests/fuzz (clang only)" OFF)

list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")
include(BlocksimTargets)
blocksim_sanitizers("${BLOCKSIM_SANITIZE}" ${BLOCKSIM_FUZZ})

# Every dependency is a Debian 12 package; nothing is downloaded.
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(Boost 1.74 REQUIRED)
find_package(pugixml REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(PNG REQUIRED)
find_package(Freetype REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(MUPARSER REQUIRED IMPORTED_TARGET muparser)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)

add_subdirectory(core)
add_subdirectory(blocks)
add_subdirectory(renderer)
add_subdirectory(apps)

if(BLOCKSIM_BUILD_TESTS)
  find_package(GTest REQUIRED)
  find_package(Threads REQUIRED)
  enable_testing()
  add_subdirectory(tests)
endif()
if(BLOCKSIM_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()

include(BlocksimInstall)
