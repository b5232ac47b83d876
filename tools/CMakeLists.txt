# One executable, `feudalnav`; each command's file registers its own subcommand. The folders
# follow the wings: cli/ (the shell every command shares), framework/ (run, validate, graph, tap,
# security), sim/, learning/, eval/ (bench), monitor/ (the monitor page and Foxglove).
find_package(CLI11 REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs highgui)
file(GLOB FEUDALNAV_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/framework/*.cpp)
add_executable(feudalnav ${FEUDALNAV_CLI_SOURCES} monitor/live_endpoint.cpp)
target_link_libraries(feudalnav PRIVATE feudalnav_framework feudalnav_example_actors ${OpenCV_LIBS} CLI11::CLI11)
target_include_directories(feudalnav PRIVATE ${OpenCV_INCLUDE_DIRS} ${CMAKE_CURRENT_SOURCE_DIR})
if(FEUDALNAV_BUILD_SIM)
  # The commands that need the simulator, the agent or libtorch.
  file(GLOB FEUDALNAV_WING_COMMAND_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/sim/*.cpp
       ${CMAKE_CURRENT_SOURCE_DIR}/learning/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/eval/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/monitor/*.cpp)
  list(REMOVE_ITEM FEUDALNAV_WING_COMMAND_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/monitor/live_endpoint.cpp)
  target_sources(feudalnav PRIVATE ${FEUDALNAV_WING_COMMAND_SOURCES})
  # The monitor page (run --monitor, feudalnav monitor) draws top-down maps with the simulator;
  # its page and script travel in the binary.
  feudalnav_embed_text(FEUDALNAV_MONITOR_HTML feudalnav_monitor_html ${CMAKE_CURRENT_SOURCE_DIR}/monitor/index.html)
  feudalnav_embed_text(FEUDALNAV_MONITOR_JS feudalnav_monitor_js ${CMAKE_CURRENT_SOURCE_DIR}/monitor/monitor.js)
  target_sources(feudalnav PRIVATE ${FEUDALNAV_MONITOR_HTML} ${FEUDALNAV_MONITOR_JS})
  target_compile_definitions(feudalnav PRIVATE FEUDALNAV_WITH_SIM)
  target_link_libraries(feudalnav PRIVATE feudalnav_sim feudalnav_actors feudalnav_learning feudalnav_eval yaml-cpp nlohmann_json::nlohmann_json)
endif()
install(TARGETS feudalnav RUNTIME DESTINATION bin)
