# The learning wing: the scripted demonstrator and DAgger's rollouts, LAVN trajectories, the
# datasets networks train on, clustering, the held-out scores, and the goal matcher's
# calibration. It builds the agent's inputs with the agent's own code (the actors' public
# headers), so that what a network is trained on is what it sees in an episode.
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs features2d)
find_package(nlohmann_json REQUIRED)
file(GLOB FEUDALNAV_LEARNING_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
# OBJECT, like the actors it builds on: a consumer links both and gets each object once.
add_library(feudalnav_learning OBJECT ${FEUDALNAV_LEARNING_SOURCES})
target_include_directories(feudalnav_learning PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(feudalnav_learning PUBLIC feudalnav_actors feudalnav_framework feudalnav_sim feudalnav_nets
  ${OpenCV_LIBS} nlohmann_json::nlohmann_json)
