# SDNAV_NUMPY_PYTHON: a python3 interpreter that imports numpy, for the Python module and the
# tests that run Python. The first python3 on PATH may lack numpy (pyenv, virtualenvs), so try it,
# then the system one; -DSDNAV_NUMPY_PYTHON=/path/to/python3 overrides. Empty when none is found.
if(NOT SDNAV_NUMPY_PYTHON)
  find_program(SDNAV_PYTHON3_ON_PATH NAMES python3)
  foreach(candidate ${SDNAV_PYTHON3_ON_PATH} /usr/bin/python3)
    if(NOT SDNAV_NUMPY_PYTHON AND EXISTS "${candidate}")
      execute_process(COMMAND ${candidate} -c "import numpy" RESULT_VARIABLE numpy_missing OUTPUT_QUIET ERROR_QUIET)
      if(numpy_missing EQUAL 0)
        set(SDNAV_NUMPY_PYTHON ${candidate} CACHE FILEPATH "python3 with numpy (the Python module, tools/read_model.py's test)")
      endif()
    endif()
  endforeach()
endif()
