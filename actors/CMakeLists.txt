# The FeudalNav actors: join the framework and the simulator.
#   src/sim/        the simulator and the judge as actors
#   src/agent/      the three feudal levels and the goal matcher (agent actors)
#   src/baselines/  oracle, depth explorer, random agent, the learning-free mid-level manager
#   src/vision/     keypoint matching shared by the agent actors
#   nets/           the learned networks (libtorch), behind a header with no libtorch in it
find_package(CycloneDDS REQUIRED)
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs features2d calib3d)
find_package(nlohmann_json REQUIRED)
find_package(Torch REQUIRED)
idlc_generate(TARGET feudalnav_nav_idl FILES ${CMAKE_CURRENT_SOURCE_DIR}/idl/nav.idl
  INCLUDES ${PROJECT_SOURCE_DIR}/framework/idl WARNINGS no-implicit-extensibility)
get_target_property(FEUDALNAV_NAV_IDL_SOURCES feudalnav_nav_idl INTERFACE_SOURCES)
feudalnav_embed_text(FEUDALNAV_NAV_IDL_TEXT feudalnav_nav_idl_text ${CMAKE_CURRENT_SOURCE_DIR}/idl/nav.idl)

# The networks: the only target that compiles against libtorch's headers.
file(GLOB FEUDALNAV_NET_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/nets/src/*.cpp)
add_library(feudalnav_nets STATIC ${FEUDALNAV_NET_SOURCES})
target_include_directories(feudalnav_nets PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/nets/include)
target_link_libraries(feudalnav_nets PRIVATE ${TORCH_LIBRARIES} ${CMAKE_DL_LIBS} nlohmann_json::nlohmann_json)
# libtorch's headers are not -Wextra clean; they are system headers to us.
target_include_directories(feudalnav_nets SYSTEM PRIVATE ${TORCH_INCLUDE_DIRS})

file(GLOB_RECURSE FEUDALNAV_ACTOR_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
# OBJECT library: actor registrations are static initialisers and must all be linked.
add_library(feudalnav_actors OBJECT ${FEUDALNAV_ACTOR_SOURCES} ${FEUDALNAV_NAV_IDL_SOURCES} ${FEUDALNAV_NAV_IDL_TEXT})
target_include_directories(feudalnav_actors PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include ${CMAKE_CURRENT_BINARY_DIR})
target_include_directories(feudalnav_actors PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(feudalnav_actors PUBLIC feudalnav_framework feudalnav_sim feudalnav_nets ${OpenCV_LIBS} nlohmann_json::nlohmann_json)
target_include_directories(feudalnav_actors PRIVATE ${OpenCV_INCLUDE_DIRS})
