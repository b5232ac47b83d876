# The learned networks (ResNet-18 encoders and WayNets, their training, the weight-file format):
# the only target that compiles against libtorch's headers. Its public headers
# (include/feudalnav/nets/) include no libtorch, so the actors and commands that use a
# network build without it.
find_package(Torch REQUIRED)
find_package(nlohmann_json REQUIRED)
file(GLOB FEUDALNAV_NET_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(feudalnav_nets STATIC ${FEUDALNAV_NET_SOURCES})
target_include_directories(feudalnav_nets PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(feudalnav_nets PRIVATE ${TORCH_LIBRARIES} ${CMAKE_DL_LIBS} nlohmann_json::nlohmann_json)
# libtorch's headers are not -Wextra clean; they are system headers to us.
target_include_directories(feudalnav_nets SYSTEM PRIVATE ${TORCH_INCLUDE_DIRS})
