# tools/: the sdnav command line, evaluation, figures. Uses every other layer.
# Everything but main.cpp goes into a library so the tests can link it.
file(GLOB SDNAV_TOOLS_SOURCES CONFIGURE_DEPENDS
     ${CMAKE_CURRENT_SOURCE_DIR}/*/*.cpp)
list(FILTER SDNAV_TOOLS_SOURCES EXCLUDE REGEX "/cli/main\\.cpp$|/python/")

# The drawing layer of tools/plot/ (canvas, axes, palette, charts, maps, flight views) on OpenCV's
# core and imgproc alone, so that the Python module can draw a flight (render()) without CLI11,
# the PNG codecs or the evaluation code. What needs those stays in sdnav_tools: figure.cpp (PNG
# files) and paper_figures.cpp (evaluation statistics). The palette names and colours its series
# through tools/results/series.cpp, which therefore comes along, with the algorithm words and the
# controller registry of sdnav_nets it reads them from.
# A new drawing file is listed here by hand; any other tools file goes to sdnav_tools by the glob.
set(SDNAV_PLOT_SOURCES)
foreach(file plot/axes plot/bar_chart plot/canvas plot/flight_view plot/legend plot/line_chart plot/oblique_view
             plot/palette plot/scene plot/scene_marks plot/ticks plot/top_view results/series)
  list(APPEND SDNAV_PLOT_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/${file}.cpp)
endforeach()
list(REMOVE_ITEM SDNAV_TOOLS_SOURCES ${SDNAV_PLOT_SOURCES})
add_library(sdnav_plot STATIC ${SDNAV_PLOT_SOURCES})
target_include_directories(sdnav_plot PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(sdnav_plot PUBLIC sdnav_nets sdnav_envs opencv_core opencv_imgproc)

add_library(sdnav_tools STATIC ${SDNAV_TOOLS_SOURCES})
target_include_directories(sdnav_tools PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(sdnav_tools PUBLIC sdnav_plot sdnav_nets sdnav_envs sdnav_core
                      opencv_core opencv_imgproc opencv_imgcodecs CLI11::CLI11)

add_executable(sdnav cli/main.cpp)
target_link_libraries(sdnav PRIVATE sdnav_tools)
target_compile_definitions(sdnav PRIVATE SDNAV_VERSION="${PROJECT_VERSION}")

# The `sdnav` Python module (docs/python.md): built when pybind11 and a python3 with numpy are found.
option(SDNAV_BUILD_PYTHON "Build the sdnav Python module (pybind11)" ON)
if(SDNAV_BUILD_PYTHON)
  add_subdirectory(python)
endif()
