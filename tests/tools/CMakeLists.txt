sdnav_add_test_suite(tools_tests NEEDS_CLI sdnav_tools)
include(${CMAKE_CURRENT_SOURCE_DIR}/read_model_compare.cmake)  # sdnav act vs tools/read_model.py
include(${CMAKE_CURRENT_SOURCE_DIR}/reproduce_slurm.cmake)  # reproduce --scheduler slurm on a local cluster
