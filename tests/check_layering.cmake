# Fails when a layer includes a header from a layer it must not know (docs/architecture.md):
#   core/base/         -> nothing of the project, and no Eigen or Ceres: the floor everything stands on
#   core/              -> core/ (the engine and its base)
#   envs/              -> envs/ and core/base/ only: never the autodiff engine, and no Eigen or Ceres
#   nets/memory/       -> core/, envs/
#   nets/agent/        -> the above, nets/memory/
#   nets/policies/     -> the above, nets/agent/
#   nets/controllers/  -> the above, nets/policies/
#   nets/training/     -> the above, nets/controllers/
#   tools/             -> anything
# A file directly in nets/ is a violation too: every file of nets/ belongs to one of its folders.
set(allowed_base "core/base/")
set(allowed_core "core/")
set(allowed_envs "envs/|core/base/")
set(allowed_memory "core/|envs/|nets/memory/")
set(allowed_agent "${allowed_memory}|nets/agent/")
set(allowed_policies "${allowed_agent}|nets/policies/")
set(allowed_controllers "${allowed_policies}|nets/controllers/")
set(allowed_training "${allowed_controllers}|nets/training/")
set(no_engine_libraries "^#include <(Eigen|unsupported/Eigen|ceres)")
set(violations "")

file(GLOB loose ${ROOT}/nets/*.h ${ROOT}/nets/*.cpp)
foreach(f ${loose})
  list(APPEND violations "${f}: in nets/ itself, not in one of its folders")
endforeach()
file(GLOB nets_folders LIST_DIRECTORIES true ${ROOT}/nets/*)
foreach(d ${nets_folders})
  get_filename_component(name ${d} NAME)
  if(IS_DIRECTORY ${d} AND NOT DEFINED allowed_${name})
    list(APPEND violations "${d}: a folder of nets/ this check has no rule for")
  endif()
endforeach()

foreach(layer base core envs memory agent policies controllers training)
  if(layer STREQUAL "base")
    file(GLOB_RECURSE files ${ROOT}/core/base/*.h ${ROOT}/core/base/*.cpp)
  elseif(layer MATCHES "^(core|envs)$")
    file(GLOB_RECURSE files ${ROOT}/${layer}/*.h ${ROOT}/${layer}/*.cpp)
  else()
    file(GLOB_RECURSE files ${ROOT}/nets/${layer}/*.h ${ROOT}/nets/${layer}/*.cpp)
  endif()
  if(layer STREQUAL "core")
    list(FILTER files EXCLUDE REGEX "^${ROOT}/core/base/")
  endif()
  foreach(f ${files})
    file(STRINGS ${f} lines REGEX "^#include [\"<]")
    foreach(line ${lines})
      if(line MATCHES "^#include \"" AND NOT line MATCHES "^#include \"(${allowed_${layer}})")
        list(APPEND violations "${f}: ${line}")
      elseif(layer MATCHES "^(base|envs)$" AND line MATCHES "${no_engine_libraries}")
        list(APPEND violations "${f}: ${line} (the ${layer} layer uses no engine library)")
      endif()
    endforeach()
  endforeach()
endforeach()
list(LENGTH violations n)
if(n GREATER 0)
  string(REPLACE ";" "\n" msg "${violations}")
  message(FATAL_ERROR "layering violated:\n${msg}")
endif()
message(STATUS "layering respected")
