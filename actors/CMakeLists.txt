# The FeudalNav actors: join the framework and the simulator.
#   src/sim/        the simulator and the judge as actors
#   src/agent/      the three feudal levels and the goal matcher (agent actors)
#   src/baselines/  oracle, depth explorer, random agent, the learning-free mid-level manager
#   src/vision/     keypoint matching shared by the agent actors
#   include/feudalnav/actors/  the messages, and the agent's building blocks that learning/ and the
#                   commands reuse (the worker grid, network inputs, memory proxy map, keypoints)
find_package(CycloneDDS REQUIRED)
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs features2d calib3d)
find_package(nlohmann_json REQUIRED)
idlc_generate(TARGET feudalnav_nav_idl FILES ${CMAKE_CURRENT_SOURCE_DIR}/idl/nav.idl
  INCLUDES ${PROJECT_SOURCE_DIR}/framework/idl WARNINGS no-implicit-extensibility)
get_target_property(FEUDALNAV_NAV_IDL_SOURCES feudalnav_nav_idl INTERFACE_SOURCES)
feudalnav_embed_text(FEUDALNAV_NAV_IDL_TEXT feudalnav_nav_idl_text ${CMAKE_CURRENT_SOURCE_DIR}/idl/nav.idl)

file(GLOB_RECURSE FEUDALNAV_ACTOR_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
# `feudalnav validate --list` groups the actor types by the folder that registers them.
foreach(wing sim:simulator agent:agent baselines:baselines)
  string(REPLACE ":" ";" pair ${wing})
  list(GET pair 0 folder)
  list(GET pair 1 label)
  file(GLOB sources ${CMAKE_CURRENT_SOURCE_DIR}/src/${folder}/*.cpp)
  set_source_files_properties(${sources} PROPERTIES COMPILE_DEFINITIONS "FEUDALNAV_ACTOR_LIBRARY=\"${label}\"")
endforeach()
# OBJECT library: actor registrations are static initialisers and must all be linked.
add_library(feudalnav_actors OBJECT ${FEUDALNAV_ACTOR_SOURCES} ${FEUDALNAV_NAV_IDL_SOURCES} ${FEUDALNAV_NAV_IDL_TEXT})
target_include_directories(feudalnav_actors PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include ${CMAKE_CURRENT_BINARY_DIR})
target_include_directories(feudalnav_actors PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(feudalnav_actors PUBLIC feudalnav_framework feudalnav_sim feudalnav_nets ${OpenCV_LIBS} nlohmann_json::nlohmann_json)
# Public: the vision headers (keypoints, the whole-view cue) speak cv::Mat.
target_include_directories(feudalnav_actors PUBLIC ${OpenCV_INCLUDE_DIRS})
