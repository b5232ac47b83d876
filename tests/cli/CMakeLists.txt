# End-to-end checks of the `feudalnav` command line, as a user would run it.
foreach(script validate_and_run tap_and_replay deploy_agreement)
  add_test(NAME cli.${script} COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/${script}.sh $<TARGET_FILE:feudalnav> ${CMAKE_SOURCE_DIR})
  set_tests_properties(cli.${script} PROPERTIES LABELS cli TIMEOUT 120)
endforeach()
# Processes that must find each other over DDS within a few seconds: run alone,
# so that the suite's other tests do not starve their discovery (on 2 cores,
# 4 loaded processes of each test beside them delayed it past 10 s).
set_tests_properties(cli.deploy_agreement PROPERTIES RUN_SERIAL TRUE)

# An outside C program reading a deployed run (framework/examples/outside_reader.c).
add_test(NAME cli.outside_reader COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/outside_reader.sh $<TARGET_FILE:feudalnav>
         ${CMAKE_SOURCE_DIR} $<TARGET_FILE:feudalnav_outside_reader>)
set_tests_properties(cli.outside_reader PROPERTIES LABELS cli TIMEOUT 120)
add_test(NAME cli.claim_takeover COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/claim_takeover.sh $<TARGET_FILE:feudalnav>
         ${CMAKE_SOURCE_DIR} $<TARGET_FILE:feudalnav_claim_copier>)
set_tests_properties(cli.claim_takeover PROPERTIES LABELS cli TIMEOUT 120 RUN_SERIAL TRUE)


add_test(NAME cli.security COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/security.sh $<TARGET_FILE:feudalnav> ${CMAKE_SOURCE_DIR})
set_tests_properties(cli.security PROPERTIES LABELS cli TIMEOUT 120 SKIP_RETURN_CODE 77)

# `feudalnav bench` (bench_common.sh holds their shared helpers).
if(FEUDALNAV_BUILD_SIM)
  foreach(script results_command outside_checkout bench_resume bench_reuse bench_shards bench_errors bench_any_graph agent_graphs episode_sets gibson_scene storeys
          hostile_files dagger render_poses walkable)
    add_test(NAME cli.${script} COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/${script}.sh $<TARGET_FILE:feudalnav> ${CMAKE_SOURCE_DIR})
    set_tests_properties(cli.${script} PROPERTIES LABELS cli TIMEOUT 300)
  endforeach()
endif()

# A one-node Slurm cluster started by the test (slurm-wlm, munge): tools/slurm/ end to end.
if(FEUDALNAV_BUILD_SIM)
  add_test(NAME cli.slurm_cluster COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/slurm_cluster.sh $<TARGET_FILE:feudalnav> ${CMAKE_SOURCE_DIR})
  set_tests_properties(cli.slurm_cluster PROPERTIES LABELS cli TIMEOUT 600)
endif()

# Watching runs: MCAP read by an independent reader (node; skipped without it).
if(FEUDALNAV_BUILD_SIM)
  add_test(NAME cli.mcap COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/mcap.sh $<TARGET_FILE:feudalnav> ${CMAKE_SOURCE_DIR})
  set_tests_properties(cli.mcap PROPERTIES LABELS cli TIMEOUT 180 SKIP_RETURN_CODE 77)
  add_test(NAME cli.live_views COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/live_views.sh $<TARGET_FILE:feudalnav> ${CMAKE_SOURCE_DIR})
  set_tests_properties(cli.live_views PROPERTIES LABELS cli TIMEOUT 300 SKIP_RETURN_CODE 77)
endif()

# The learning commands: teleop in a window on a virtual display; the chain on a tiny dataset.
if(FEUDALNAV_BUILD_SIM)
  add_test(NAME cli.teleop COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/teleop.sh $<TARGET_FILE:feudalnav>)
  set_tests_properties(cli.teleop PROPERTIES LABELS cli TIMEOUT 120 SKIP_RETURN_CODE 77)
  add_test(NAME cli.learning_chain COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/learning_chain.sh $<TARGET_FILE:feudalnav>)
  set_tests_properties(cli.learning_chain PROPERTIES LABELS cli TIMEOUT 600)
endif()

add_test(NAME cli.usage COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/usage.sh $<TARGET_FILE:feudalnav>)
set_tests_properties(cli.usage PROPERTIES LABELS cli TIMEOUT 180)

add_test(NAME cli.find_package COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/find_package.sh ${CMAKE_BINARY_DIR} ${CMAKE_SOURCE_DIR})
set_tests_properties(cli.find_package PROPERTIES LABELS cli TIMEOUT 300)
