# `sdnav act` against tools/read_model.py (tests/tools/read_model_compare.sh), and sdnav act's
# error contract. Included from tests/tools/CMakeLists.txt.
add_executable(read_model_fixture ${CMAKE_CURRENT_LIST_DIR}/read_model_fixture.cpp)
target_link_libraries(read_model_fixture PRIVATE sdnav_nets)

# The comparison needs an interpreter with numpy (SDNAV_NUMPY_PYTHON).
include(${PROJECT_SOURCE_DIR}/tools/python/numpy_python.cmake)

set(driver ${CMAKE_CURRENT_LIST_DIR}/read_model_compare.sh)
set(work ${CMAKE_CURRENT_BINARY_DIR}/read_model_compare)
add_test(NAME sdnav_act_errors
         COMMAND bash ${driver} errors $<TARGET_FILE:sdnav> $<TARGET_FILE:read_model_fixture> ${work}/errors)
add_test(NAME read_model_matches_sdnav_act
         COMMAND bash ${driver} compare $<TARGET_FILE:sdnav> $<TARGET_FILE:read_model_fixture> ${work}/compare
                 "${SDNAV_NUMPY_PYTHON}" ${PROJECT_SOURCE_DIR}/tools/read_model.py)
set_tests_properties(read_model_matches_sdnav_act PROPERTIES SKIP_RETURN_CODE 77)
