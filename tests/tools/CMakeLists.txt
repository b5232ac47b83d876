# Unit tests of the `feudalnav bench` helpers (tools/bench_*.cpp), built from their sources.
find_package(CLI11 REQUIRED)
find_package(nlohmann_json REQUIRED)
add_executable(tools_tests test_bench.cpp ${PROJECT_SOURCE_DIR}/tools/bench_table.cpp ${PROJECT_SOURCE_DIR}/tools/bench_stats.cpp
  ${PROJECT_SOURCE_DIR}/tools/bench_results.cpp ${PROJECT_SOURCE_DIR}/tools/bench_shard.cpp ${PROJECT_SOURCE_DIR}/tools/cli.cpp)
target_include_directories(tools_tests PRIVATE ${PROJECT_SOURCE_DIR}/tools)
target_link_libraries(tools_tests PRIVATE GTest::gtest_main CLI11::CLI11 nlohmann_json::nlohmann_json)
gtest_discover_tests(tools_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS tools)
