# libFuzzer targets over every loader of outside input: the safetensors container, the whole model
# loader, the scene loader and the settings reader. libFuzzer needs clang; the main build may use
# any compiler, so each fuzzer is a separate clang compile of exactly the sources it exercises.
# Skipped, with a message, when clang++ is not installed.
#
# Per target, CTest runs every seed of its corpus once under ASan/UBSan (<name>_replay) and then
# fuzzes for SDNAV_FUZZ_SECONDS (<name>); a crash leaves its input in <build>/tests/fuzz/artifacts/.
# tests/fuzz/run_long.sh runs each target for longer outside CTest (docs/faults.md has the numbers).
option(SDNAV_BUILD_FUZZERS "Build the libFuzzer targets and their CTest entries (needs clang)" ON)
if(NOT SDNAV_BUILD_FUZZERS)
  return()
endif()
find_program(SDNAV_CLANGXX NAMES clang++ clang++-14)
if(NOT SDNAV_CLANGXX)
  message(STATUS "fuzz: clang++ not found; the fuzz targets and their tests are skipped")
  return()
endif()
set(SDNAV_FUZZ_SECONDS 30 CACHE STRING "Duration of each fuzz target's CTest run")

set(include_flags -I${PROJECT_SOURCE_DIR})
get_target_property(json_includes nlohmann_json::nlohmann_json INTERFACE_INCLUDE_DIRECTORIES)
get_target_property(eigen_includes Eigen3::Eigen INTERFACE_INCLUDE_DIRECTORIES)
get_target_property(ceres_includes Ceres::ceres INTERFACE_INCLUDE_DIRECTORIES)
foreach(dir ${json_includes} ${eigen_includes} ${ceres_includes})
  if(NOT dir MATCHES "^\\$<" AND NOT dir STREQUAL "/usr/include")  # no genexes; a system dir given as -I breaks include_next
    list(APPEND include_flags -I${dir})
  endif()
endforeach()

file(GLOB base_sources CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/core/base/*.cpp)
file(GLOB core_sources CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/core/*.cpp)
file(GLOB envs_sources CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/envs/*.cpp)
file(GLOB all_headers CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/core/base/*.h ${PROJECT_SOURCE_DIR}/core/*.h
     ${PROJECT_SOURCE_DIR}/envs/*.h ${PROJECT_SOURCE_DIR}/nets/*/*.h)
set(artifacts ${CMAKE_CURRENT_BINARY_DIR}/artifacts)
file(MAKE_DIRECTORY ${artifacts})

# sdnav_add_fuzzer(<name> SOURCES <files> CORPUS <seed dir> [DICT <file>] [MAX_LEN <bytes>] [BUILT_BY_TEST])
# The seed corpus in the source tree is only read; new inputs go to <build>/tests/fuzz/<name>_corpus.
# BUILT_BY_TEST: a large compile (all of core/ again, with sanitizers: minutes on 2 cores) is not
# part of ALL, so that a clang-only compile error fails this test rather than everyone's build; its
# first CTest entry <name>_build builds it (a fixture), or `cmake --build . --target <name>`.
function(sdnav_add_fuzzer name)
  cmake_parse_arguments(F "BUILT_BY_TEST" "CORPUS;DICT;MAX_LEN" "SOURCES" ${ARGN})
  set(binary ${CMAKE_CURRENT_BINARY_DIR}/${name})
  add_custom_command(
    OUTPUT ${binary}
    COMMAND ${SDNAV_CLANGXX} -std=c++20 -g -O1 -fno-omit-frame-pointer -DEIGEN_DONT_PARALLELIZE
            "-DSDNAV_ISA_LEVEL=\"portable\""  # built without -march: core/isa.cpp
            -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined
            ${SDNAV_WARNING_FLAGS} ${include_flags}  # the main build's warnings: clang's fail CI too
            ${F_SOURCES} -o ${binary}
    DEPENDS ${F_SOURCES} ${all_headers}
    COMMENT "Building libFuzzer target ${name} with ${SDNAV_CLANGXX}"
    VERBATIM)
  set(work_corpus ${CMAKE_CURRENT_BINARY_DIR}/${name}_corpus)
  file(MAKE_DIRECTORY ${work_corpus})
  set(options -max_len=${F_MAX_LEN} -timeout=10 -rss_limit_mb=2048 -malloc_limit_mb=1024 -print_final_stats=1
              -artifact_prefix=${artifacts}/${name}-)
  if(F_DICT)
    list(APPEND options -dict=${F_DICT})
  endif()
  if(F_BUILT_BY_TEST)
    add_custom_target(${name} DEPENDS ${binary})
    add_test(NAME ${name}_build COMMAND ${CMAKE_COMMAND} --build ${CMAKE_BINARY_DIR} --target ${name})
    set_tests_properties(${name}_build PROPERTIES FIXTURES_SETUP ${name}_binary TIMEOUT 1200)
  else()
    add_custom_target(${name} ALL DEPENDS ${binary})
  endif()
  add_test(NAME ${name}_replay COMMAND ${binary} -runs=0 -rss_limit_mb=2048 ${F_CORPUS})
  add_test(NAME ${name} COMMAND ${binary} -max_total_time=${SDNAV_FUZZ_SECONDS} ${options} ${work_corpus} ${F_CORPUS})
  set_tests_properties(${name} PROPERTIES TIMEOUT 300)
  if(F_BUILT_BY_TEST)
    set_tests_properties(${name}_replay ${name} PROPERTIES FIXTURES_REQUIRED ${name}_binary)
  endif()
  # For tests/fuzz/run_long.sh: the target's binary, corpus and options, one line per target.
  string(REPLACE ";" " " options_text "${options}")
  file(APPEND ${CMAKE_CURRENT_BINARY_DIR}/targets.txt "${name} ${binary} ${work_corpus} ${F_CORPUS} ${options_text}\n")
endfunction()
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/targets.txt "")

set(model_corpus ${PROJECT_SOURCE_DIR}/tests/data/models/fuzz_corpus)
set(model_dict ${CMAKE_CURRENT_SOURCE_DIR}/safetensors.dict)

# core::parse_safetensors: container rules and a bit-exact write/read round trip.
sdnav_add_fuzzer(fuzz_safetensors SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_safetensors.cpp
                 ${PROJECT_SOURCE_DIR}/core/safetensors.cpp ${base_sources}
                 CORPUS ${model_corpus} DICT ${model_dict} MAX_LEN 8192)

# The whole model loader: container + nets::model_from_tensor_file + a forward pass.
sdnav_add_fuzzer(fuzz_model_file BUILT_BY_TEST SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_model_file.cpp
                 ${core_sources} ${base_sources} ${envs_sources}
                 ${PROJECT_SOURCE_DIR}/nets/agent/network.cpp ${PROJECT_SOURCE_DIR}/nets/policies/model_file.cpp
                 ${PROJECT_SOURCE_DIR}/nets/agent/action_mapping.cpp
                 ${PROJECT_SOURCE_DIR}/nets/agent/observation_mapping.cpp ${PROJECT_SOURCE_DIR}/nets/memory/actor_memory.cpp
                 ${PROJECT_SOURCE_DIR}/nets/memory/local_map_memory.cpp
                 CORPUS ${model_corpus} DICT ${model_dict} MAX_LEN 8192)

# The scene loader and a replay of what it accepts (`sdnav eval --scene`).
sdnav_add_fuzzer(fuzz_scene SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_scene.cpp ${envs_sources} ${base_sources}
                 CORPUS ${PROJECT_SOURCE_DIR}/tests/data/envs/fuzz_corpus DICT ${CMAKE_CURRENT_SOURCE_DIR}/json.dict
                 MAX_LEN 16384)

# The settings reader over every section of a config file (`--config`); env.layout's check reads
# the layout registry, which takes the scene generators along (envs_sources), agent.algorithm's
# the algorithms' (nets/agent/algorithm.cpp and its files) and agent.actor_memory's the memory
# kinds' (nets/memory/actor_memory.cpp).
file(GLOB algorithm_sources CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/nets/agent/algorithms/*.cpp)
sdnav_add_fuzzer(fuzz_settings SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_settings.cpp ${base_sources}
                 ${envs_sources} ${PROJECT_SOURCE_DIR}/nets/training/run_config.cpp
                 ${PROJECT_SOURCE_DIR}/nets/agent/agent_config.cpp ${PROJECT_SOURCE_DIR}/nets/agent/recipe.cpp
                 ${PROJECT_SOURCE_DIR}/nets/agent/algorithm.cpp ${algorithm_sources}
                 ${PROJECT_SOURCE_DIR}/nets/memory/actor_memory.cpp ${PROJECT_SOURCE_DIR}/nets/memory/local_map_memory.cpp
                 CORPUS ${PROJECT_SOURCE_DIR}/data/configs DICT ${CMAKE_CURRENT_SOURCE_DIR}/json.dict
                 MAX_LEN 8192)
