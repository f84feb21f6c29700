# libFuzzer target over core::parse_safetensors. libFuzzer needs clang; the main build may use
# any compiler, so the fuzzer is a separate small clang compile of core/safetensors.cpp and
# core/base/ (no dependency but nlohmann-json). Skipped, with a message, when clang++ is not installed.
option(SDNAV_BUILD_FUZZERS "Build the libFuzzer targets and their CTest entries (needs clang)" ON)
if(NOT SDNAV_BUILD_FUZZERS)
  return()
endif()
find_program(SDNAV_CLANGXX NAMES clang++ clang++-14)
if(NOT SDNAV_CLANGXX)
  message(STATUS "fuzz: clang++ not found; fuzz_safetensors and its tests are skipped")
  return()
endif()

get_target_property(json_includes nlohmann_json::nlohmann_json INTERFACE_INCLUDE_DIRECTORIES)
set(include_flags -I${PROJECT_SOURCE_DIR})
foreach(dir ${json_includes})
  if(NOT dir STREQUAL "/usr/include")  # a system dir given as -I breaks libstdc++'s include_next
    list(APPEND include_flags -I${dir})
  endif()
endforeach()

file(GLOB base_sources CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/core/base/*.cpp)
file(GLOB base_headers CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/core/base/*.h)
set(fuzzer ${CMAKE_CURRENT_BINARY_DIR}/fuzz_safetensors)
set(sources ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_safetensors.cpp ${PROJECT_SOURCE_DIR}/core/safetensors.cpp ${base_sources})
add_custom_command(
  OUTPUT ${fuzzer}
  COMMAND ${SDNAV_CLANGXX} -std=c++20 -g -O1 -fno-omit-frame-pointer
          -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined
          ${include_flags} ${sources} -o ${fuzzer}
  DEPENDS ${sources} ${PROJECT_SOURCE_DIR}/core/safetensors.h ${base_headers}
  COMMENT "Building libFuzzer target fuzz_safetensors with ${SDNAV_CLANGXX}"
  VERBATIM)
add_custom_target(fuzz_safetensors ALL DEPENDS ${fuzzer})

set(corpus ${PROJECT_SOURCE_DIR}/tests/data/models/fuzz_corpus)
# New inputs go to the build tree; the seed corpus in the source tree is only read.
set(work_corpus ${CMAKE_CURRENT_BINARY_DIR}/corpus)
set(artifacts ${CMAKE_CURRENT_BINARY_DIR}/artifacts)
file(MAKE_DIRECTORY ${work_corpus} ${artifacts})

# Every seed (valid and broken) once, under ASan/UBSan.
add_test(NAME fuzz_safetensors_replay COMMAND ${fuzzer} -runs=0 ${corpus})
# A bounded fuzzing run; a crash leaves its input in ${artifacts}.
set(SDNAV_FUZZ_SECONDS 30 CACHE STRING "Duration of the fuzz_safetensors CTest run")
add_test(NAME fuzz_safetensors
         COMMAND ${fuzzer} -max_total_time=${SDNAV_FUZZ_SECONDS} -max_len=8192 -timeout=10
                 -rss_limit_mb=2048 -print_final_stats=1
                 -dict=${CMAKE_CURRENT_SOURCE_DIR}/safetensors.dict
                 -artifact_prefix=${artifacts}/ ${work_corpus} ${corpus})
set_tests_properties(fuzz_safetensors PROPERTIES TIMEOUT 300)

# The whole model loader (container + nets::model_from_tensor_file + a forward pass): core/, the
# two nets/ files and Eigen, compiled again with clang. envs/env_config.cpp is left out (see the
# link shim in fuzz_model_file.cpp).
file(GLOB core_sources CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/core/*.cpp)
set(model_fuzzer ${CMAKE_CURRENT_BINARY_DIR}/fuzz_model_file)
set(model_sources ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_model_file.cpp ${core_sources} ${base_sources}
                  ${PROJECT_SOURCE_DIR}/nets/network.cpp ${PROJECT_SOURCE_DIR}/nets/model_file.cpp)
get_target_property(eigen_includes Eigen3::Eigen INTERFACE_INCLUDE_DIRECTORIES)
get_target_property(ceres_includes Ceres::ceres INTERFACE_INCLUDE_DIRECTORIES)
set(model_include_flags ${include_flags})
foreach(dir ${eigen_includes} ${ceres_includes})
  if(NOT dir MATCHES "^\\$<" AND NOT dir STREQUAL "/usr/include")  # no genexes, no system dir
    list(APPEND model_include_flags -I${dir})
  endif()
endforeach()
file(GLOB model_headers CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/core/*.h ${base_headers} ${PROJECT_SOURCE_DIR}/nets/network.h
     ${PROJECT_SOURCE_DIR}/nets/model_file.h ${PROJECT_SOURCE_DIR}/envs/*.h)
add_custom_command(
  OUTPUT ${model_fuzzer}
  COMMAND ${SDNAV_CLANGXX} -std=c++20 -g -O1 -fno-omit-frame-pointer -DEIGEN_DONT_PARALLELIZE
          "-DSDNAV_ISA_LEVEL=\"portable\""  # built without -march: core/isa.cpp
          -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined
          ${model_include_flags} ${model_sources} -o ${model_fuzzer}
  DEPENDS ${model_sources} ${model_headers}
  COMMENT "Building libFuzzer target fuzz_model_file with ${SDNAV_CLANGXX}"
  VERBATIM)
# Not part of ALL: it recompiles all of core/ with sanitizers (minutes on 2 cores), and a
# clang-only compile error in core/ should fail this test, not everyone's build. The first
# test builds it (a CTest fixture); `cmake --build . --target fuzz_model_file` does it by hand.
add_custom_target(fuzz_model_file DEPENDS ${model_fuzzer})
add_test(NAME fuzz_model_file_build
         COMMAND ${CMAKE_COMMAND} --build ${CMAKE_BINARY_DIR} --target fuzz_model_file)
set_tests_properties(fuzz_model_file_build PROPERTIES FIXTURES_SETUP fuzz_model_file_binary TIMEOUT 1200)

set(model_work_corpus ${CMAKE_CURRENT_BINARY_DIR}/model_corpus)
file(MAKE_DIRECTORY ${model_work_corpus})
add_test(NAME fuzz_model_file_replay COMMAND ${model_fuzzer} -runs=0 ${corpus})
add_test(NAME fuzz_model_file
         COMMAND ${model_fuzzer} -max_total_time=${SDNAV_FUZZ_SECONDS} -max_len=8192 -timeout=10
                 -rss_limit_mb=2048 -print_final_stats=1
                 -dict=${CMAKE_CURRENT_SOURCE_DIR}/safetensors.dict
                 -artifact_prefix=${artifacts}/model- ${model_work_corpus} ${corpus})
set_tests_properties(fuzz_model_file PROPERTIES TIMEOUT 300)
set_tests_properties(fuzz_model_file_replay fuzz_model_file PROPERTIES FIXTURES_REQUIRED fuzz_model_file_binary)
