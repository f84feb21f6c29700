include(GoogleTest)

# One GoogleTest executable per layer: every *_test.cpp in the folder.
function(sdnav_add_test_suite name)
  file(GLOB srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
  add_executable(${name} ${srcs})
  target_link_libraries(${name} PRIVATE ${ARGN} GTest::gtest_main GTest::gmock)
  target_compile_definitions(${name} PRIVATE
    SDNAV_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/data"
    SDNAV_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    SDNAV_BINARY="$<TARGET_FILE:sdnav>")
  add_dependencies(${name} sdnav)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 120)
endfunction()

foreach(layer core envs nets tools)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${layer}/CMakeLists.txt)
    add_subdirectory(${layer})
  endif()
endforeach()

# The layering rule of docs/architecture.md, checked on every run.
add_test(NAME layering COMMAND ${CMAKE_COMMAND} -DROOT=${PROJECT_SOURCE_DIR}
         -P ${CMAKE_CURRENT_SOURCE_DIR}/check_layering.cmake)
