# The `sdnav` Python package (docs/python.md): the C++ extension `sdnav._sdnav` plus the pure-Python
# files of sdnav/, assembled in <build>/tools/python/sdnav so that PYTHONPATH=<build>/tools/python
# imports it from the build tree; `cmake --install` copies the same folder.
include(${CMAKE_CURRENT_LIST_DIR}/numpy_python.cmake)
if(NOT SDNAV_NUMPY_PYTHON)
  message(STATUS "sdnav Python module: not built (no python3 with numpy; install python3-numpy)")
  return()
endif()
set(Python_EXECUTABLE ${SDNAV_NUMPY_PYTHON})
find_package(Python 3 COMPONENTS Interpreter Development.Module)
find_package(pybind11 2.6 CONFIG QUIET)  # after Python: pybind11 then uses FindPython's choice
if(NOT Python_FOUND OR NOT pybind11_FOUND)
  message(STATUS "sdnav Python module: not built (needs pybind11-dev and python3-dev)")
  return()
endif()
message(STATUS "sdnav Python module: for ${Python_EXECUTABLE} (Python ${Python_VERSION}), pybind11 ${pybind11_VERSION}")

# A shared module links the static layers, which must therefore be position-independent code.
# sdnav_plot (tools/plot's drawing on OpenCV core and imgproc) draws UavEnv.render(); the rest of
# tools/ (CLI11, PNG codecs, evaluation) stays out of the module.
set_target_properties(sdnav_base sdnav_core sdnav_envs ${SDNAV_NETS_LIBRARIES} sdnav_plot PROPERTIES POSITION_INDEPENDENT_CODE ON)

set(package_dir ${CMAKE_CURRENT_BINARY_DIR}/sdnav)
file(GLOB SDNAV_PYTHON_BINDINGS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
# Without pybind11's -flto: it would apply to these few binding files only (the static layers are
# built without it), which gains nothing and makes lto-wrapper warn about serial compilation.
# Defining the variable is what tells pybind11_add_module to leave link-time optimisation alone.
set(CMAKE_INTERPROCEDURAL_OPTIMIZATION OFF)
pybind11_add_module(sdnav_python MODULE ${SDNAV_PYTHON_BINDINGS})
target_link_libraries(sdnav_python PRIVATE sdnav_nets sdnav_plot)
set_target_properties(sdnav_python PROPERTIES OUTPUT_NAME _sdnav LIBRARY_OUTPUT_DIRECTORY ${package_dir})

file(GLOB SDNAV_PYTHON_FILES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/sdnav/*.py)
foreach(file ${SDNAV_PYTHON_FILES})
  get_filename_component(name ${file} NAME)
  configure_file(${file} ${package_dir}/${name} COPYONLY)
endforeach()

# Where `cmake --install` puts the package, relative to CMAKE_INSTALL_PREFIX: the interpreter's own
# layout (Debian: lib/python3.X/dist-packages, which /usr/local/... puts on sys.path).
if(NOT SDNAV_PYTHON_INSTALL_DIR)
  execute_process(COMMAND ${Python_EXECUTABLE} -c
    "import sys; leaf = 'dist-packages' if any(p.endswith('dist-packages') for p in sys.path) else 'site-packages'; print(f'lib/python{sys.version_info[0]}.{sys.version_info[1]}/{leaf}')"
    OUTPUT_VARIABLE python_install_dir OUTPUT_STRIP_TRAILING_WHITESPACE)
  set(SDNAV_PYTHON_INSTALL_DIR ${python_install_dir} CACHE STRING "Install folder of the sdnav Python package, relative to the prefix")
endif()
install(TARGETS sdnav_python LIBRARY DESTINATION ${SDNAV_PYTHON_INSTALL_DIR}/sdnav COMPONENT python)
install(FILES ${SDNAV_PYTHON_FILES} DESTINATION ${SDNAV_PYTHON_INSTALL_DIR}/sdnav COMPONENT python)
