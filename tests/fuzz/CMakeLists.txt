# libFuzzer target over core::parse_safetensors. libFuzzer needs clang; the main build may use
# any compiler, so the fuzzer is a separate small clang compile of core/safetensors.cpp (it has
# no dependency but nlohmann-json). Skipped, with a message, when clang++ is not installed.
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
  list(APPEND include_flags -I${dir})
endforeach()

set(fuzzer ${CMAKE_CURRENT_BINARY_DIR}/fuzz_safetensors)
set(sources ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_safetensors.cpp ${PROJECT_SOURCE_DIR}/core/safetensors.cpp)
add_custom_command(
  OUTPUT ${fuzzer}
  COMMAND ${SDNAV_CLANGXX} -std=c++20 -g -O1 -fno-omit-frame-pointer
          -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined
          ${include_flags} ${sources} -o ${fuzzer}
  DEPENDS ${sources} ${PROJECT_SOURCE_DIR}/core/safetensors.h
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
