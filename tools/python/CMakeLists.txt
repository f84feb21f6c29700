# The `sdnav` Python package (docs/python.md): the C++ extension `sdnav._sdnav` plus the pure-Python
# files of sdnav/, assembled in <build>/tools/python/sdnav so that PYTHONPATH=<build>/tools/python
# imports it from the build tree; `cmake --install` copies the same folder.
include(${CMAKE_CURRENT_LIST_DIR}/numpy_python.cmake)
if(NOT SDNAV_NUMPY_PYTHON)
  message(STATUS "sdnav Python module: not built (no python3 with numpy; install python3-numpy)")
  return()
endif()
set(Python_EXECUTABLE ${SDNAV_NUMPY_PYTHON})
# GLOBAL: tests/python builds a second package with the same function (sdnav_python_package).
find_package(Python 3 COMPONENTS Interpreter Development.Module GLOBAL)
find_package(pybind11 2.6 CONFIG QUIET GLOBAL)  # after Python: pybind11 then uses FindPython's choice
if(NOT Python_FOUND OR NOT pybind11_FOUND)
  message(STATUS "sdnav Python module: not built (needs pybind11-dev and python3-dev)")
  return()
endif()
message(STATUS "sdnav Python module: for ${Python_EXECUTABLE} (Python ${Python_VERSION}), pybind11 ${pybind11_VERSION}")

# A shared module links the static layers, which must therefore be position-independent code.
# sdnav_plot (tools/plot's drawing on OpenCV core and imgproc) draws UavEnv.render(); the rest of
# tools/ (CLI11, PNG codecs, evaluation) stays out of the module.
set_target_properties(sdnav_base sdnav_core sdnav_envs ${SDNAV_NETS_LIBRARIES} sdnav_plot PROPERTIES POSITION_INDEPENDENT_CODE ON)

# The package in `package_dir`: the extension from the bindings plus any further sources given (a
# test's registered toys, tests/python/CMakeLists.txt), and the pure-Python files beside it.
function(sdnav_python_package target package_dir)
  file(GLOB bindings CONFIGURE_DEPENDS ${CMAKE_CURRENT_FUNCTION_LIST_DIR}/*.cpp)
  file(GLOB python_files CONFIGURE_DEPENDS ${CMAKE_CURRENT_FUNCTION_LIST_DIR}/sdnav/*.py)
  # Without pybind11's -flto: it would apply to these few binding files only (the static layers are
  # built without it), which gains nothing and makes lto-wrapper warn about serial compilation.
  # Defining the variable is what tells pybind11_add_module to leave link-time optimisation alone.
  set(CMAKE_INTERPROCEDURAL_OPTIMIZATION OFF)
  pybind11_add_module(${target} MODULE ${bindings} ${ARGN})
  target_link_libraries(${target} PRIVATE sdnav_nets sdnav_plot)
  set_target_properties(${target} PROPERTIES OUTPUT_NAME _sdnav LIBRARY_OUTPUT_DIRECTORY ${package_dir})
  foreach(file ${python_files})
    get_filename_component(name ${file} NAME)
    configure_file(${file} ${package_dir}/${name} COPYONLY)
  endforeach()
endfunction()
sdnav_python_package(sdnav_python ${CMAKE_CURRENT_BINARY_DIR}/sdnav)

# Where `cmake --install` puts the package, relative to CMAKE_INSTALL_PREFIX: the interpreter's own
# layout (Debian: lib/python3.X/dist-packages, which /usr/local/... puts on sys.path).
if(NOT SDNAV_PYTHON_INSTALL_DIR)
  execute_process(COMMAND ${Python_EXECUTABLE} -c
    "import sys; leaf = 'dist-packages' if any(p.endswith('dist-packages') for p in sys.path) else 'site-packages'; print(f'lib/python{sys.version_info[0]}.{sys.version_info[1]}/{leaf}')"
    OUTPUT_VARIABLE python_install_dir OUTPUT_STRIP_TRAILING_WHITESPACE)
  set(SDNAV_PYTHON_INSTALL_DIR ${python_install_dir} CACHE STRING "Install folder of the sdnav Python package, relative to the prefix")
endif()
file(GLOB SDNAV_PYTHON_FILES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/sdnav/*.py)
install(TARGETS sdnav_python LIBRARY DESTINATION ${SDNAV_PYTHON_INSTALL_DIR}/sdnav COMPONENT python)
install(FILES ${SDNAV_PYTHON_FILES} DESTINATION ${SDNAV_PYTHON_INSTALL_DIR}/sdnav COMPONENT python)
