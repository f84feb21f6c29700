# envs/: the 3-D UAV world. Uses core/base/ (sdnav_base) only: never the engine,
# nets/ or tools/.
file(GLOB SDNAV_ENVS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(sdnav_envs STATIC ${SDNAV_ENVS_SOURCES})
target_include_directories(sdnav_envs PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(sdnav_envs PUBLIC sdnav_base nlohmann_json::nlohmann_json)
