sdnav_add_test_suite(tools_tests NEEDS_CLI sdnav_tools)
include(${CMAKE_CURRENT_SOURCE_DIR}/read_model_compare.cmake)  # sdnav act vs tools/read_model.py
include(${CMAKE_CURRENT_SOURCE_DIR}/reproduce_slurm.cmake)  # reproduce --scheduler slurm on a local cluster
find_package(Python3 COMPONENTS Interpreter)
if(Python3_Interpreter_FOUND)  # tools/flight_report.py on a real evaluation's trajectories
  add_test(NAME flight_report_accounts_for_every_failure
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/flight_report_test.sh $<TARGET_FILE:sdnav> ${Python3_EXECUTABLE}
                   ${PROJECT_SOURCE_DIR}/tools/flight_report.py ${CMAKE_CURRENT_BINARY_DIR}/flight_report)
endif()

# sdnav plus four files: a toy controller, a toy world layout, a toy memory kind and a toy algorithm,
# each registered as any is (tests/tools/toy_controller.cpp, toy_layout.cpp, toy_memory.cpp,
# toy_algorithm.cpp), flown through `sdnav train`, `eval` and `act`.
add_executable(sdnav_with_toys ${PROJECT_SOURCE_DIR}/tools/cli/main.cpp ${CMAKE_CURRENT_SOURCE_DIR}/toy_controller.cpp
                               ${CMAKE_CURRENT_SOURCE_DIR}/toy_layout.cpp ${CMAKE_CURRENT_SOURCE_DIR}/toy_memory.cpp
                               ${CMAKE_CURRENT_SOURCE_DIR}/toy_algorithm.cpp)
target_link_libraries(sdnav_with_toys PRIVATE sdnav_tools)
add_test(NAME toys_fly_through_sdnav_eval
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/toys_test.sh $<TARGET_FILE:sdnav_with_toys> ${CMAKE_CURRENT_BINARY_DIR}/toys)
