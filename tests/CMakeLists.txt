include(GoogleTest)

# Framework tests: small actors of their own, no sim/ or actors/.
file(GLOB FRAMEWORK_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/framework/*.cpp)
if(FRAMEWORK_TEST_SOURCES)
  add_executable(framework_tests ${FRAMEWORK_TEST_SOURCES})
  target_link_libraries(framework_tests PRIVATE feudalnav_framework feudalnav_example_actors GTest::gtest)
  target_compile_definitions(framework_tests PRIVATE
    FEUDALNAV_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/framework/data"
    FEUDALNAV_BINARY_DIR="${CMAKE_BINARY_DIR}")
  set(FRAMEWORK_TEST_ENV "")
  if(FEUDALNAV_TSAN)
    # Child processes (multi-process tests) inherit this too.
    set(FRAMEWORK_TEST_ENV "TSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/tsan.supp halt_on_error=1 second_deadlock_stack=1")
  endif()
  gtest_discover_tests(framework_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS framework ENVIRONMENT "${FRAMEWORK_TEST_ENV}")
endif()

if(FEUDALNAV_BUILD_SIM)
  file(GLOB SIM_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/sim/*.cpp)
  if(SIM_TEST_SOURCES)
    find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs)
    add_executable(sim_tests ${SIM_TEST_SOURCES})
    target_link_libraries(sim_tests PRIVATE feudalnav_sim GTest::gtest_main ${OpenCV_LIBS})
    target_compile_definitions(sim_tests PRIVATE FEUDALNAV_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/sim/data")
    gtest_discover_tests(sim_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS sim)
  endif()
endif()

# Actor tests: the framework and the simulator together.
if(FEUDALNAV_BUILD_SIM)
  file(GLOB ACTOR_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/actors/*.cpp)
  if(ACTOR_TEST_SOURCES)
    add_executable(actors_tests ${ACTOR_TEST_SOURCES})
    target_link_libraries(actors_tests PRIVATE feudalnav_actors GTest::gtest_main)
    gtest_discover_tests(actors_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS actors)
  endif()
endif()

# CLI tests (scripts run against the built binary) are registered in cli/.
if(FEUDALNAV_BUILD_TOOLS AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/cli/CMakeLists.txt)
  add_subdirectory(cli)
endif()
