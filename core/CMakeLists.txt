# core/: the autodiff engine, modules, optimisers and the tensor file container, on top of
# core/base/ (sdnav_base). Knows nothing of envs/, nets/ or tools/.
add_subdirectory(base)
file(GLOB SDNAV_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(sdnav_core STATIC ${SDNAV_CORE_SOURCES})
target_include_directories(sdnav_core PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(sdnav_core PUBLIC sdnav_base Eigen3::Eigen Ceres::ceres nlohmann_json::nlohmann_json)
# Only this file needs the level's name (the -march flag itself applies to every file).
set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/isa.cpp PROPERTIES
                            COMPILE_DEFINITIONS SDNAV_ISA_LEVEL="${SDNAV_ISA_LEVEL}")
# Adam's loop vectorises only if std::sqrt need not set errno (nobody reads it); the result bits
# are the same, sqrt being correctly rounded in vector registers too.
set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/optim.cpp PROPERTIES COMPILE_OPTIONS -fno-math-errno)
