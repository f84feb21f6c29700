sdnav_add_test_suite(tools_tests NEEDS_CLI sdnav_tools)
include(${CMAKE_CURRENT_SOURCE_DIR}/read_model_compare.cmake)  # sdnav act vs tools/read_model.py
include(${CMAKE_CURRENT_SOURCE_DIR}/reproduce_slurm.cmake)  # reproduce --scheduler slurm on a local cluster
find_package(Python3 COMPONENTS Interpreter)
if(Python3_Interpreter_FOUND)  # tools/flight_report.py on a real evaluation's trajectories
  add_test(NAME flight_report_accounts_for_every_failure
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/flight_report_test.sh $<TARGET_FILE:sdnav> ${Python3_EXECUTABLE}
                   ${PROJECT_SOURCE_DIR}/tools/flight_report.py ${CMAKE_CURRENT_BINARY_DIR}/flight_report)
endif()
