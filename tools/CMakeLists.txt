# tools/: the sdnav command line, evaluation, figures. Uses every other layer.
# Everything but main.cpp goes into a library so the tests can link it.
file(GLOB SDNAV_TOOLS_SOURCES CONFIGURE_DEPENDS
     ${CMAKE_CURRENT_SOURCE_DIR}/*/*.cpp)
list(FILTER SDNAV_TOOLS_SOURCES EXCLUDE REGEX "/cli/main\\.cpp$|/python/")
add_library(sdnav_tools STATIC ${SDNAV_TOOLS_SOURCES})
target_include_directories(sdnav_tools PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(sdnav_tools PUBLIC sdnav_nets sdnav_envs sdnav_core
                      opencv_core opencv_imgproc opencv_imgcodecs CLI11::CLI11)

add_executable(sdnav cli/main.cpp)
target_link_libraries(sdnav PRIVATE sdnav_tools)
target_compile_definitions(sdnav PRIVATE SDNAV_VERSION="${PROJECT_VERSION}")

# The `sdnav` Python module (docs/python.md): built when pybind11 and a python3 with numpy are found.
option(SDNAV_BUILD_PYTHON "Build the sdnav Python module (pybind11)" ON)
if(SDNAV_BUILD_PYTHON)
  add_subdirectory(python)
endif()
