cmake_minimum_required(VERSION 3.25)
project(sdnav VERSION 0.1.0 LANGUAGES CXX)

# Release unless the user asks otherwise: training speed is the product.
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(SDNAV_NATIVE "Compile with -march=native (faster GEMM; results may differ in the last bits from a portable build, see docs/performance.md)" OFF)
option(SDNAV_BUILD_TESTS "Build the GoogleTest suites" ON)
option(SDNAV_BUILD_BENCHMARKS "Build the Google Benchmark micro-benchmarks" ON)

# Bit-for-bit determinism: no fast-math, no FMA contraction that differs between
# scalar and vector code paths chosen by the compiler.
add_compile_options(-Wall -Wextra -ffp-contract=off)
if(SDNAV_NATIVE)
  add_compile_options(-march=native)
endif()
# Eigen must never spawn threads inside an update (determinism, see docs/architecture.md).
add_compile_definitions(EIGEN_DONT_PARALLELIZE)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(Ceres 2.1 REQUIRED)
find_package(OpenCV 4.6 REQUIRED COMPONENTS core imgproc imgcodecs)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)

# The source revision is written into every model file's metadata.
execute_process(COMMAND git rev-parse --short=12 HEAD
                WORKING_DIRECTORY ${CMAKE_SOURCE_DIR}
                OUTPUT_VARIABLE SDNAV_GIT_REVISION OUTPUT_STRIP_TRAILING_WHITESPACE
                ERROR_QUIET)
if(NOT SDNAV_GIT_REVISION)
  set(SDNAV_GIT_REVISION "unknown")
endif()

add_subdirectory(core)
add_subdirectory(envs)
add_subdirectory(nets)
add_subdirectory(tools)

if(SDNAV_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()
