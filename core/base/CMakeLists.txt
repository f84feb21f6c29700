# core/base/: what the engine and the world both stand on: the random generators, whole-file
# reading and atomic writing, the folder lock, the progress line, the strict settings reader,
# number formatting, angles.
# Knows nothing of the rest of core/ or of any other layer.
file(GLOB SDNAV_BASE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(sdnav_base STATIC ${SDNAV_BASE_SOURCES})
target_include_directories(sdnav_base PUBLIC ${PROJECT_SOURCE_DIR})
find_package(Threads REQUIRED)  # the folder lock's heartbeat
target_link_libraries(sdnav_base PUBLIC nlohmann_json::nlohmann_json Threads::Threads)
