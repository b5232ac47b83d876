# The simulator: knows nothing of actors; builds and tests on its own.
find_package(embree 3 REQUIRED)
find_package(Eigen3 REQUIRED NO_MODULE)
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs videoio features2d calib3d)
find_package(assimp REQUIRED)
find_package(ZLIB REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(Threads REQUIRED)
# Recast (Debian's librecast-dev, no CMake package): the heightfield of WalkableSurface::Recast.
find_path(RECAST_INCLUDE_DIR recastnavigation/Recast.h)
find_library(RECAST_LIBRARY Recast)
if(NOT RECAST_INCLUDE_DIR OR NOT RECAST_LIBRARY)
  message(FATAL_ERROR "Recast not found: install Debian's librecast-dev (tools/setup.sh does)")
endif()

file(GLOB FEUDALNAV_SIM_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(feudalnav_sim ${FEUDALNAV_SIM_SOURCES})
add_library(feudalnav::sim ALIAS feudalnav_sim)
target_include_directories(feudalnav_sim PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>)
target_link_libraries(feudalnav_sim
  PUBLIC Eigen3::Eigen
  PRIVATE embree ${OpenCV_LIBS} assimp::assimp ZLIB::ZLIB yaml-cpp nlohmann_json::nlohmann_json Threads::Threads ${RECAST_LIBRARY})
target_include_directories(feudalnav_sim PRIVATE ${OpenCV_INCLUDE_DIRS} ${RECAST_INCLUDE_DIR})
