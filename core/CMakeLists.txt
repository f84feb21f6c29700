# core/: the autodiff engine, modules, optimisers and the tensor file container.
# Knows nothing of envs/, nets/ or tools/.
file(GLOB SDNAV_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(sdnav_core STATIC ${SDNAV_CORE_SOURCES})
target_include_directories(sdnav_core PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(sdnav_core PUBLIC Eigen3::Eigen Ceres::ceres nlohmann_json::nlohmann_json)
# Only this file knows the level, so a level change recompiles the rest for its flags alone.
set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/isa.cpp PROPERTIES
                            COMPILE_DEFINITIONS SDNAV_ISA_LEVEL="${SDNAV_ISA_LEVEL}")
