# nets/: agents, replay, noise, the training loop, model files. Uses core/ and envs/.
file(GLOB SDNAV_NETS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(sdnav_nets STATIC ${SDNAV_NETS_SOURCES})
target_include_directories(sdnav_nets PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(sdnav_nets PUBLIC sdnav_core sdnav_envs)
target_compile_definitions(sdnav_nets PRIVATE SDNAV_GIT_REVISION="${SDNAV_GIT_REVISION}")
