include(GoogleTest)

# Framework tests: small actors of their own, no sim/ or actors/.
file(GLOB FRAMEWORK_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/framework/*.cpp)
if(FRAMEWORK_TEST_SOURCES)
  add_executable(framework_tests ${FRAMEWORK_TEST_SOURCES})
  target_link_libraries(framework_tests PRIVATE feudalnav_framework feudalnav_example_actors GTest::gtest ${FEUDALNAV_ZSTD_LIBRARY})
  # An actor plugin, loaded by a graph's `plugins:` list in the tests. It
  # resolves the framework's symbols from the test binary that loads it.
  add_library(feudalnav_test_plugin MODULE ${CMAKE_CURRENT_SOURCE_DIR}/framework/plugin/plugin_actor.cpp)
  target_include_directories(feudalnav_test_plugin PRIVATE $<TARGET_PROPERTY:feudalnav_framework,INTERFACE_INCLUDE_DIRECTORIES>)
  set_target_properties(feudalnav_test_plugin PROPERTIES LINK_FLAGS "-Wl,--allow-shlib-undefined")
  add_dependencies(framework_tests feudalnav_test_plugin)
  set_target_properties(framework_tests PROPERTIES ENABLE_EXPORTS ON)  # plugins see the framework's symbols
  target_compile_definitions(framework_tests PRIVATE FEUDALNAV_TEST_PLUGIN="$<TARGET_FILE:feudalnav_test_plugin>")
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
    find_package(OpenCV REQUIRED COMPONENTS core imgproc features2d)
    target_link_libraries(actors_tests PRIVATE feudalnav_actors GTest::gtest_main ${OpenCV_LIBS})
    # The agent's rules are tested through its private headers (actors/src).
    target_include_directories(actors_tests PRIVATE ${PROJECT_SOURCE_DIR}/actors/src ${OpenCV_INCLUDE_DIRS})
    target_compile_definitions(actors_tests PRIVATE FEUDALNAV_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
    gtest_discover_tests(actors_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS actors TIMEOUT 600)
  endif()
endif()

# Learning tests: demonstrations, datasets, clusters, held-out scores, DAgger's rollouts.
if(FEUDALNAV_BUILD_SIM)
  file(GLOB LEARNING_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/learning/*.cpp)
  add_executable(learning_tests ${LEARNING_TEST_SOURCES})
  find_package(OpenCV REQUIRED COMPONENTS core imgcodecs)
  target_link_libraries(learning_tests PRIVATE feudalnav_learning feudalnav_actors GTest::gtest_main ${OpenCV_LIBS})
  target_compile_definitions(learning_tests PRIVATE FEUDALNAV_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  gtest_discover_tests(learning_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS learning TIMEOUT 600)
endif()

# Unit tests of the evaluation wing (eval/).
if(FEUDALNAV_BUILD_SIM)
  add_subdirectory(eval)
endif()

# The Python module (python/) against the command line.
if(TARGET feudalnav_python AND TARGET feudalnav)
  find_package(Python3 COMPONENTS Interpreter REQUIRED)
  foreach(name api actors env tick_log)
    add_test(NAME python.${name} COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider
             ${CMAKE_CURRENT_SOURCE_DIR}/python/test_${name}.py)
    set_tests_properties(python.${name} PROPERTIES LABELS python TIMEOUT 300 ENVIRONMENT
      "PYTHONPATH=${CMAKE_BINARY_DIR}/python;FEUDALNAV=$<TARGET_FILE:feudalnav>;FEUDALNAV_ROOT=${PROJECT_SOURCE_DIR}")
  endforeach()
endif()

# CLI tests (scripts run against the built binary) are registered in cli/.
if(FEUDALNAV_BUILD_TOOLS AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/cli/CMakeLists.txt)
  add_subdirectory(cli)
endif()

# libFuzzer targets (FEUDALNAV_FUZZ, clang): built with `--target fuzz_targets`, run by tests/fuzz/run.sh.
if(FEUDALNAV_FUZZ)
  add_subdirectory(fuzz)
endif()
