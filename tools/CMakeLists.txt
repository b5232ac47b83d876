# One executable; each tools/cmd_*.cpp registers its own subcommand.
file(GLOB FEUDALNAV_COMMAND_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cmd_*.cpp)
file(GLOB FEUDALNAV_SIM_COMMAND_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/sim_cmd_*.cpp)
# `bench` runs the simulator's episodes: it and its helpers build with the simulator only.
list(REMOVE_ITEM FEUDALNAV_COMMAND_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/cmd_bench.cpp)
# The learning commands (collect, teleop, cluster, train) and their helpers: tools/learn_*.cpp.
file(GLOB FEUDALNAV_LEARN_COMMAND_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/learn_*.cpp)
file(GLOB FEUDALNAV_MONITOR_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/monitor_*.cpp)
list(REMOVE_ITEM FEUDALNAV_COMMAND_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/cmd_monitor.cpp)
find_package(CLI11 REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json REQUIRED)
add_executable(feudalnav main.cpp cli.cpp graph_override.cpp live_endpoint.cpp ${FEUDALNAV_COMMAND_SOURCES})
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs highgui)
target_link_libraries(feudalnav PRIVATE feudalnav_framework feudalnav_example_actors ${OpenCV_LIBS} CLI11::CLI11)
target_include_directories(feudalnav PRIVATE ${OpenCV_INCLUDE_DIRS})
if(FEUDALNAV_BUILD_SIM)
  target_sources(feudalnav PRIVATE ${FEUDALNAV_SIM_COMMAND_SOURCES} cmd_bench.cpp
                 ${FEUDALNAV_LEARN_COMMAND_SOURCES} ${FEUDALNAV_MONITOR_SOURCES} cmd_monitor.cpp)
  # The monitor page (run --monitor, feudalnav monitor) draws top-down maps with the simulator;
  # its page and script travel in the binary.
  feudalnav_embed_text(FEUDALNAV_MONITOR_HTML feudalnav_monitor_html ${CMAKE_CURRENT_SOURCE_DIR}/monitor/index.html)
  feudalnav_embed_text(FEUDALNAV_MONITOR_JS feudalnav_monitor_js ${CMAKE_CURRENT_SOURCE_DIR}/monitor/monitor.js)
  target_sources(feudalnav PRIVATE ${FEUDALNAV_MONITOR_HTML} ${FEUDALNAV_MONITOR_JS})
  target_compile_definitions(feudalnav PRIVATE FEUDALNAV_WITH_SIM)
  target_link_libraries(feudalnav PRIVATE feudalnav_sim feudalnav_actors feudalnav_learning feudalnav_eval yaml-cpp nlohmann_json::nlohmann_json)
endif()
target_include_directories(feudalnav PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
install(TARGETS feudalnav RUNTIME DESTINATION bin)
