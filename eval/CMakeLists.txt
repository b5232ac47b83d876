# The evaluation wing: `feudalnav bench`'s harness as a library. Bench configs, episode sets,
# shards and their merge, results.jsonl, the paper's table with its intervals and statistics
# (one implementation: Wilson intervals, McNemar, Holm, the house bootstrap), charts by gnuplot,
# and the top-down maps of episodes.
find_package(nlohmann_json REQUIRED)
find_package(yaml-cpp REQUIRED)
file(GLOB FEUDALNAV_EVAL_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(feudalnav_eval STATIC ${FEUDALNAV_EVAL_SOURCES})
target_include_directories(feudalnav_eval PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(feudalnav_eval PUBLIC feudalnav_framework feudalnav_sim nlohmann_json::nlohmann_json yaml-cpp)
# Episode sets are listed in the simulator actor's own order (feudalnav/actors/sim_assets.hpp).
target_link_libraries(feudalnav_eval PRIVATE feudalnav_actors)
