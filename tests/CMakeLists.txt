include(GoogleTest)

# One GoogleTest executable per layer: every *_test.cpp in the folder.
#   sdnav_add_test_suite(name [NEEDS_CLI] libs...)
# NEEDS_CLI: the tests run the built `sdnav` binary (its path is SDNAV_BINARY), so it is built first.
function(sdnav_add_test_suite name)
  cmake_parse_arguments(PARSE_ARGV 1 arg "NEEDS_CLI" "" "")
  file(GLOB srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
  add_executable(${name} ${srcs})
  target_link_libraries(${name} PRIVATE ${arg_UNPARSED_ARGUMENTS} GTest::gtest_main GTest::gmock)
  target_compile_definitions(${name} PRIVATE
    SDNAV_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/data"
    SDNAV_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  if(arg_NEEDS_CLI)
    target_compile_definitions(${name} PRIVATE SDNAV_BINARY="$<TARGET_FILE:sdnav>")
    add_dependencies(${name} sdnav)
  endif()
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 120)
endfunction()

foreach(layer core envs nets tools regression learning python)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${layer}/CMakeLists.txt)
    add_subdirectory(${layer})
  endif()
endforeach()

if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/CMakeLists.txt)  # libFuzzer targets (need clang)
  add_subdirectory(fuzz)
endif()

# The layering rule of docs/architecture.md, checked on every run.
add_test(NAME layering COMMAND ${CMAKE_COMMAND} -DROOT=${PROJECT_SOURCE_DIR}
         -P ${CMAKE_CURRENT_SOURCE_DIR}/check_layering.cmake)
