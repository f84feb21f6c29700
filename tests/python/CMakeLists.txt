# The sdnav Python module's tests: unittest files run through the numpy python3 by CTest. The ones
# of the real Gymnasium find it through SDNAV_GYMNASIUM_DIR, which CTest passes on from its own
# environment (.ci/run sets it; support.py says how they skip where it is neither set nor installed).
if(NOT TARGET sdnav_python)
  message(STATUS "tests/python: skipped (the Python module is not built)")
  return()
endif()

add_executable(episode_fixture episode_fixture.cpp)
target_link_libraries(episode_fixture PRIVATE sdnav_envs)

set(python_env
    "PYTHONPATH=$<TARGET_FILE_DIR:sdnav_python>/.."
    "SDNAV_SOURCE_DIR=${PROJECT_SOURCE_DIR}"
    "SDNAV_BINARY=$<TARGET_FILE:sdnav>"
    "SDNAV_EPISODE_FIXTURE=$<TARGET_FILE:episode_fixture>"
    "SDNAV_BUILD_DIR=${PROJECT_BINARY_DIR}"
    "SDNAV_CMAKE=${CMAKE_COMMAND}"
    "SDNAV_PYTHON_INSTALL_DIR=${SDNAV_PYTHON_INSTALL_DIR}")
file(GLOB python_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.py)
foreach(test_file ${python_tests})
  get_filename_component(name ${test_file} NAME_WE)
  add_test(NAME python_${name} COMMAND ${SDNAV_NUMPY_PYTHON} ${test_file})
  set_tests_properties(python_${name} PROPERTIES ENVIRONMENT "${python_env}" LABELS python)
endforeach()

# The toy memory kind through Python (toy_memory.py): the same bindings linked with
# tests/tools/toy_memory.cpp, its one file, in a package of their own beside the plain one.
if(TARGET sdnav_with_toys)
  set(toys_package ${CMAKE_CURRENT_BINARY_DIR}/with_toys/sdnav)
  sdnav_python_package(sdnav_python_with_toys ${toys_package} ${PROJECT_SOURCE_DIR}/tests/tools/toy_memory.cpp)
  add_test(NAME python_toy_memory COMMAND ${SDNAV_NUMPY_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/toy_memory.py)
  set_tests_properties(python_toy_memory PROPERTIES LABELS python ENVIRONMENT
    "PYTHONPATH=${toys_package}/..;SDNAV_PLAIN_PYTHONPATH=$<TARGET_FILE_DIR:sdnav_python>/..;SDNAV_BINARY=$<TARGET_FILE:sdnav_with_toys>;SDNAV_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
endif()
