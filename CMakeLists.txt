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

option(SDNAV_BUILD_TESTS "Build the GoogleTest suites" ON)

# Bit-for-bit determinism: no fast-math, no FMA contraction that differs between
# scalar and vector code paths chosen by the compiler.
add_compile_options(-ffp-contract=off)
# The warnings every target is built with (they change no generated code). SDNAV_WERROR makes them
# errors; `tools/setup.sh` sets it in both modes (one set of compile flags), so a new warning fails
# CI. tests/fuzz passes the same list to its clang compiles.
option(SDNAV_WERROR "Treat compiler warnings as errors" OFF)
set(SDNAV_WARNING_FLAGS -Wall -Wextra -Wshadow -Wnon-virtual-dtor -Woverloaded-virtual)
if(SDNAV_WERROR)
  list(APPEND SDNAV_WARNING_FLAGS -Werror)
endif()
add_compile_options(${SDNAV_WARNING_FLAGS})

# The instruction-set level fixes the arithmetic of a build: Eigen's kernels (vector width, FMA)
# follow it, so two machines of one level compute the same bits and two levels do not
# (docs/regression.md). `auto` takes the widest level of this fixed list that the build machine
# runs; `portable` is plain x86-64 (SSE2) for any 64-bit x86 CPU.
set(SDNAV_ISA_LEVELS portable x86-64-v2 x86-64-v3 x86-64-v4)
set(SDNAV_ISA auto CACHE STRING "Instruction-set level: auto, portable, x86-64-v2, x86-64-v3 or x86-64-v4")
set_property(CACHE SDNAV_ISA PROPERTY STRINGS auto ${SDNAV_ISA_LEVELS})
if(DEFINED CACHE{SDNAV_NATIVE})
  message(WARNING "SDNAV_NATIVE is gone and ignored: SDNAV_ISA=auto (the default) builds for the widest "
                  "level this machine runs; -DSDNAV_ISA=portable builds for any x86-64 CPU")
  unset(SDNAV_NATIVE CACHE)
endif()
if(SDNAV_ISA STREQUAL "auto")
  if(CMAKE_CROSSCOMPILING OR NOT CMAKE_SYSTEM_PROCESSOR MATCHES "^(x86_64|AMD64|amd64)$")
    set(SDNAV_ISA_LEVEL portable)
  else()
    try_run(isa_run isa_compiled SOURCE_FROM_CONTENT detect_isa_level.cpp [=[
      #include <cstdio>
      int main() {
        __builtin_cpu_init();
        const char* level = "portable";
        if (__builtin_cpu_supports("x86-64-v2")) level = "x86-64-v2";
        if (__builtin_cpu_supports("x86-64-v3")) level = "x86-64-v3";
        if (__builtin_cpu_supports("x86-64-v4")) level = "x86-64-v4";
        std::fputs(level, stdout);
        return 0;
      }]=]
      RUN_OUTPUT_VARIABLE detected)
    if(isa_compiled AND isa_run EQUAL 0 AND detected IN_LIST SDNAV_ISA_LEVELS)
      set(SDNAV_ISA_LEVEL ${detected})
    else()
      message(WARNING "could not detect the instruction-set level of this machine; building portable "
                      "(choose one with -DSDNAV_ISA=x86-64-v3, say)")
      set(SDNAV_ISA_LEVEL portable)
    endif()
  endif()
elseif(SDNAV_ISA IN_LIST SDNAV_ISA_LEVELS)
  set(SDNAV_ISA_LEVEL ${SDNAV_ISA})
else()
  message(FATAL_ERROR "SDNAV_ISA='${SDNAV_ISA}' is not one of: auto ${SDNAV_ISA_LEVELS}")
endif()
if(NOT SDNAV_ISA_LEVEL STREQUAL "portable")
  add_compile_options(-march=${SDNAV_ISA_LEVEL})
endif()
message(STATUS "sdnav instruction-set level: ${SDNAV_ISA_LEVEL} (SDNAV_ISA=${SDNAV_ISA})")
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
# The layers the Python module links are position-independent code whether or not the module is
# built, so that a tree configured before pybind11 was installed (setup.sh run, then test)
# recompiles none of them once it is.
set_target_properties(sdnav_base sdnav_core sdnav_envs ${SDNAV_NETS_LIBRARIES} sdnav_plot PROPERTIES POSITION_INDEPENDENT_CODE ON)

if(SDNAV_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()
