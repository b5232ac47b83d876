# Unit tests of the evaluation wing (eval/): the table, its statistics, results.jsonl, shards.
add_executable(eval_tests test_bench.cpp)
target_link_libraries(eval_tests PRIVATE feudalnav_eval GTest::gtest_main)
gtest_discover_tests(eval_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS eval)
