# The roadrig binary: exit codes and messages for good and bad input.
set(ROADRIG_BIN $<TARGET_FILE:roadrig>)
set(CLI_DATA ${CMAKE_CURRENT_SOURCE_DIR}/data)
add_test(NAME cli.case_step_prints_metrics
         COMMAND ${CMAKE_COMMAND} -DBIN=${ROADRIG_BIN} -DEXPECT_CODE=0
                 "-DEXPECT_OUT=max_roll_deg +1\\.0604" -DARGS=case|step
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_exit.cmake)
add_test(NAME cli.bad_vehicle_file_exits_2
         COMMAND ${CMAKE_COMMAND} -DBIN=${ROADRIG_BIN} -DEXPECT_CODE=2
                 "-DEXPECT_ERR=negative_mass.yaml: m1_kg: must be > 0"
                 -DARGS=case|step|--vehicle|${CLI_DATA}/negative_mass.yaml
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_exit.cmake)
add_test(NAME cli.unknown_key_exits_2
         COMMAND ${CMAKE_COMMAND} -DBIN=${ROADRIG_BIN} -DEXPECT_CODE=2
                 "-DEXPECT_ERR=unknown_key.yaml: kf_n_per_mm: unknown key"
                 -DARGS=case|step|--vehicle|${CLI_DATA}/unknown_key.yaml
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_exit.cmake)
add_test(NAME cli.bad_usage_exits_2
         COMMAND ${CMAKE_COMMAND} -DBIN=${ROADRIG_BIN} -DEXPECT_CODE=2 -DARGS=case|nosuchcase
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_exit.cmake)
set(RUN_OUT ${CMAKE_CURRENT_BINARY_DIR}/run_step)
add_test(NAME cli.run_writes_trace_and_summary
         COMMAND ${CMAKE_COMMAND} -DBIN=${ROADRIG_BIN} -DEXPECT_CODE=0 -DEXPECT_OUT=results:
                 -DARGS=run|${ROADRIG_SOURCE_ROOT}/scenarios/paper/step.yaml|--out|${RUN_OUT}
                 -DEXPECT_FILES=${RUN_OUT}/trace.csv|${RUN_OUT}/summary.json
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_exit.cmake)
add_test(NAME cli.run_bad_set_exits_2
         COMMAND ${CMAKE_COMMAND} -DBIN=${ROADRIG_BIN} -DEXPECT_CODE=2
                 "-DEXPECT_ERR=vehicle.kf_n_per_m: must be >= 0"
                 -DARGS=run|${ROADRIG_SOURCE_ROOT}/scenarios/paper/step.yaml|--set|vehicle.kf_n_per_m=-1|--out|${RUN_OUT}_bad
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_exit.cmake)
add_test(NAME cli.run_missing_scenario_exits_2
         COMMAND ${CMAKE_COMMAND} -DBIN=${ROADRIG_BIN} -DEXPECT_CODE=2 "-DEXPECT_ERR=no such file"
                 -DARGS=run|/nonexistent/scenario.yaml
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_exit.cmake)
add_test(NAME cli.describe_says_the_recorded_hash
         COMMAND ${CMAKE_COMMAND} -DBIN=${ROADRIG_BIN} -DWORK=${CMAKE_CURRENT_BINARY_DIR}
                 -DSCENARIO=${ROADRIG_SOURCE_ROOT}/scenarios/paper/step.yaml
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/describe_cli.cmake)
add_test(NAME cli.sweep_jobs_and_shards
         COMMAND ${CMAKE_COMMAND} -DBIN=${ROADRIG_BIN} -DWORK=${CMAKE_CURRENT_BINARY_DIR}
                 -DSWEEP=${ROADRIG_SOURCE_ROOT}/scenarios/sweeps/paper.yaml
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/sweep_cli.cmake)
add_test(NAME cli.sweep_bad_shard_exits_2
         COMMAND ${CMAKE_COMMAND} -DBIN=${ROADRIG_BIN} -DEXPECT_CODE=2 "-DEXPECT_ERR=--shard"
                 -DARGS=sweep|${ROADRIG_SOURCE_ROOT}/scenarios/sweeps/paper.yaml|--shard|3/2
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_exit.cmake)
# roadrig plot and roadrig report: the figures decoded and read back (figure_check.py), the
# verdicts recomputed from the tables. Python 3 with its standard library only.
find_package(Python3 COMPONENTS Interpreter REQUIRED)
add_test(NAME cli.plot_draws_the_trace
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/plot_cli.py --bin ${ROADRIG_BIN}
                 --work ${CMAKE_CURRENT_BINARY_DIR}/plot_cli
                 --scenario ${ROADRIG_SOURCE_ROOT}/scenarios/paper/step.yaml
                 --scenario ${ROADRIG_SOURCE_ROOT}/scenarios/paper/pit.yaml)
add_test(NAME cli.report_paper_verdicts_follow_the_sweep
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/report_cli.py --bin ${ROADRIG_BIN}
                 --work ${CMAKE_CURRENT_BINARY_DIR}/report_cli
                 --sweep ${ROADRIG_SOURCE_ROOT}/scenarios/sweeps/paper.yaml)
# Pass/fail runs: expect blocks, roadrig check, JUnit XML (docs/ci.md); a launch on domain 163.
add_test(NAME cli.expectations_pass_and_fail
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check_cli.sh ${ROADRIG_BIN} ${ROADRIG_SOURCE_ROOT}
                 ${CMAKE_CURRENT_BINARY_DIR}/check 163)
set_tests_properties(cli.expectations_pass_and_fail PROPERTIES TIMEOUT 300)
# Usage errors exit 2 before anything starts, naming the option and the rule.
set(STEP_YAML ${ROADRIG_SOURCE_ROOT}/scenarios/paper/step.yaml)
foreach(bad
    "nan_barrier_timeout|launch|${STEP_YAML}|--barrier-timeout-s|nan|--barrier-timeout-s: not a finite number: nan"
    "zero_peer_timeout|launch|${STEP_YAML}|--peer-timeout-s|0|--peer-timeout-s: value 0 not in range"
    "doctor_nan_seconds|doctor|--seconds|nan|--seconds: not a finite number: nan"
    "long_run_id|launch|${STEP_YAML}|--run-id|abcdefghijabcdefghijabcdefghijXY|--run-id: a run id is 1 to 31 characters"
    "bad_peer_address|plant|${STEP_YAML}|--peers|999.1.1.1|--peers: '999.1.1.1' is not an IPv4 address"
    "missing_qos|plant|${STEP_YAML}|--qos|/nonexistent/qos.xml|/nonexistent/qos.xml: no such file")
  string(REPLACE "|" ";" fields "${bad}")
  list(GET fields 0 name)
  list(POP_BACK fields message)
  list(REMOVE_AT fields 0)
  string(REPLACE ";" "|" args "${fields}")
  add_test(NAME cli.usage_${name}_exits_2
           COMMAND ${CMAKE_COMMAND} -DBIN=${ROADRIG_BIN} -DEXPECT_CODE=2 "-DEXPECT_ERR=${message}"
                   "-DARGS=${args}" -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_exit.cmake)
endforeach()
