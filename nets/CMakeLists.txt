# nets/: what learns and what flies, in five folders, each a library that may use the ones listed before it
# (tests/check_layering.cmake checks the includes):
#   memory/       what a policy remembers between steps (the memory kinds)
#   agent/        the networks, the agent that trains them, its settings, the algorithms
#                 (agent/algorithms/: one file each) and the recipes
#   policies/     a policy, and a trained actor from its model file as one
#   controllers/  the policies without a network (straight, apf, wallfollow) and their registry
#   training/     the training loop, its run folder and the files in it
# Uses core/ and envs/.
function(sdnav_nets_library folder)
  file(GLOB_RECURSE sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${folder}/*.cpp)
  add_library(sdnav_nets_${folder} STATIC ${sources})
  target_include_directories(sdnav_nets_${folder} PUBLIC ${PROJECT_SOURCE_DIR})
  target_link_libraries(sdnav_nets_${folder} PUBLIC ${ARGN})
  set(SDNAV_NETS_LIBRARIES ${SDNAV_NETS_LIBRARIES} sdnav_nets_${folder} PARENT_SCOPE)
endfunction()

sdnav_nets_library(memory sdnav_core sdnav_envs)
sdnav_nets_library(agent sdnav_nets_memory)
sdnav_nets_library(policies sdnav_nets_agent)
target_compile_definitions(sdnav_nets_policies PRIVATE SDNAV_GIT_REVISION="${SDNAV_GIT_REVISION}")  # model files
sdnav_nets_library(controllers sdnav_nets_policies)
sdnav_nets_library(training sdnav_nets_controllers)

# All of nets/, for tools/ and the tests.
add_library(sdnav_nets INTERFACE)
target_link_libraries(sdnav_nets INTERFACE sdnav_nets_training)
set(SDNAV_NETS_LIBRARIES ${SDNAV_NETS_LIBRARIES} PARENT_SCOPE)  # the five libraries, for their properties
