# The FeudalNav actors: join the framework and the simulator.
find_package(CycloneDDS REQUIRED)
find_package(OpenCV REQUIRED COMPONENTS core imgproc)
idlc_generate(TARGET feudalnav_nav_idl FILES ${CMAKE_CURRENT_SOURCE_DIR}/idl/nav.idl
  INCLUDES ${PROJECT_SOURCE_DIR}/framework/idl WARNINGS no-implicit-extensibility)
get_target_property(FEUDALNAV_NAV_IDL_SOURCES feudalnav_nav_idl INTERFACE_SOURCES)

file(GLOB FEUDALNAV_ACTOR_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
# OBJECT library: actor registrations are static initialisers and must all be linked.
add_library(feudalnav_actors OBJECT ${FEUDALNAV_ACTOR_SOURCES} ${FEUDALNAV_NAV_IDL_SOURCES})
target_include_directories(feudalnav_actors PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include ${CMAKE_CURRENT_BINARY_DIR})
target_link_libraries(feudalnav_actors PUBLIC feudalnav_framework feudalnav_sim PRIVATE ${OpenCV_LIBS})
target_include_directories(feudalnav_actors PRIVATE ${OpenCV_INCLUDE_DIRS})
