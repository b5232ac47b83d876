# libFuzzer targets, one per reader of untrusted input (docs/FUZZING.md).
# Each links only what it reads with; `fuzz_targets` builds them all.
find_package(ZLIB REQUIRED)
add_custom_target(fuzz_targets)

function(feudalnav_fuzz_target name)
  add_executable(${name} ${CMAKE_CURRENT_SOURCE_DIR}/${name}.cpp ${ARGN})
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  add_dependencies(fuzz_targets ${name})
endfunction()

feudalnav_fuzz_target(fuzz_graph)
target_link_libraries(fuzz_graph PRIVATE feudalnav_framework feudalnav_example_actors)

feudalnav_fuzz_target(fuzz_episodes)
target_link_libraries(fuzz_episodes PRIVATE feudalnav_sim ZLIB::ZLIB)

feudalnav_fuzz_target(fuzz_map)
target_link_libraries(fuzz_map PRIVATE feudalnav_sim)

feudalnav_fuzz_target(fuzz_mesh)
target_link_libraries(fuzz_mesh PRIVATE feudalnav_sim)

# The weight-file layout alone (no libtorch): what every model file passes first.
find_package(nlohmann_json REQUIRED)
feudalnav_fuzz_target(fuzz_weights ${PROJECT_SOURCE_DIR}/nets/src/weight_format.cpp)
target_include_directories(fuzz_weights PRIVATE ${PROJECT_SOURCE_DIR}/nets/src)
target_link_libraries(fuzz_weights PRIVATE nlohmann_json::nlohmann_json)

# Deploy-group and observer names, as security init and the graph loader check them.
feudalnav_fuzz_target(fuzz_names)
target_link_libraries(fuzz_names PRIVATE feudalnav_framework)

# A LAVN trajectory's worker_graph.json (the reader alone: no libtorch).
find_package(OpenCV REQUIRED COMPONENTS core imgcodecs)
feudalnav_fuzz_target(fuzz_trajectory ${PROJECT_SOURCE_DIR}/learning/src/lavn.cpp)
target_include_directories(fuzz_trajectory PRIVATE ${PROJECT_SOURCE_DIR}/learning/include)
target_link_libraries(fuzz_trajectory PRIVATE feudalnav_sim nlohmann_json::nlohmann_json opencv_core opencv_imgcodecs)

# The navigation message types (actors/idl/nav.idl) without the actors and libtorch.
get_target_property(FUZZ_NAV_IDL_SOURCES feudalnav_nav_idl INTERFACE_SOURCES)
feudalnav_embed_text(FUZZ_NAV_IDL_TEXT feudalnav_nav_idl_text ${PROJECT_SOURCE_DIR}/actors/idl/nav.idl)
list(APPEND FUZZ_NAV_IDL_SOURCES ${FUZZ_NAV_IDL_TEXT})
foreach(target fuzz_sample fuzz_replay)
  feudalnav_fuzz_target(${target} ${PROJECT_SOURCE_DIR}/actors/src/nav_messages.cpp ${FUZZ_NAV_IDL_SOURCES})
  target_link_libraries(${target} PRIVATE feudalnav_framework)
  target_include_directories(${target} PRIVATE ${PROJECT_SOURCE_DIR}/actors/include ${PROJECT_BINARY_DIR}/actors)
endforeach()

# Seeds for fuzz_sample from a recording (make_corpus.sh); a plain program.
add_executable(fuzz_seed_samples ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_seed_samples.cpp
  ${PROJECT_SOURCE_DIR}/actors/src/nav_messages.cpp ${FUZZ_NAV_IDL_SOURCES})
target_link_libraries(fuzz_seed_samples PRIVATE feudalnav_framework)
target_include_directories(fuzz_seed_samples PRIVATE ${PROJECT_SOURCE_DIR}/actors/include ${PROJECT_BINARY_DIR}/actors)
add_dependencies(fuzz_targets fuzz_seed_samples)

# bench's config reader (eval/src/config.cpp) alone.
find_package(yaml-cpp REQUIRED)
feudalnav_fuzz_target(fuzz_bench_config ${PROJECT_SOURCE_DIR}/eval/src/config.cpp)
target_include_directories(fuzz_bench_config PRIVATE ${PROJECT_SOURCE_DIR}/eval/include)
target_link_libraries(fuzz_bench_config PRIVATE feudalnav_framework yaml-cpp)
