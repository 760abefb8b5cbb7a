# Distributed runs: the four real processes over real Fast DDS, each test on its own domain id.
set(DIST ${CMAKE_CURRENT_SOURCE_DIR}/distributed_test.sh)
set(SC ${ROADRIG_SOURCE_ROOT}/scenarios)
# A road process of another author (tests/distributed/foreign_road.cc).
add_executable(foreign_road foreign_road.cc)
target_include_directories(foreign_road PRIVATE ${ROADRIG_SOURCE_ROOT})
target_link_libraries(foreign_road PRIVATE roadrig_road_process roadrig_sim roadrig_log)

# A run as the monitor sees it, with a fault injected into the state topic.
add_executable(fake_run fake_run.cc)
target_include_directories(fake_run PRIVATE ${ROADRIG_SOURCE_ROOT})
target_link_libraries(fake_run PRIVATE roadrig_dds roadrig_sim roadrig_log)

# The example driver on Cyclone DDS (examples/), when Cyclone DDS is there.
set(CYCLONE_DRIVER "")
if(TARGET cyclone_driver)
  set(CYCLONE_DRIVER $<TARGET_FILE:cyclone_driver>)
endif()
function(distributed_test name domain mode scenario)
  add_test(NAME distributed.${name}
           COMMAND ${DIST} $<TARGET_FILE:roadrig> ${ROADRIG_SOURCE_ROOT}
                   ${CMAKE_CURRENT_BINARY_DIR}/${name} ${domain} ${mode} ${scenario}
                   $<TARGET_FILE:foreign_road> $<TARGET_FILE:fake_run>
                   "${CYCLONE_DRIVER}")
  set_tests_properties(distributed.${name} PROPERTIES TIMEOUT 300 SKIP_RETURN_CODE 77)
endfunction()
# Four scenarios (step, pit, random_C, the closed loop), each launched plainly, over one
# transport only (shared memory, UDP), with the processes started in reverse order and under a
# CPU hog: all byte for byte equal to `roadrig run`.
set(domain 171)
set(hogs "")
foreach(case step:paper/step pit:paper/pit random_C:paper/random_C closed_loop:dlc_closed_loop_60kph)
  string(REPLACE ":" ";" parts ${case})
  list(GET parts 0 name)
  list(GET parts 1 file)
  foreach(mode launch shm udp reverse hog)
    set(test ${name}_${mode})
    if(mode STREQUAL "launch")
      set(test ${name})
    endif()
    distributed_test(${test} ${domain} ${mode} ${SC}/${file}.yaml)
    math(EXPR domain "${domain} + 1")
    if(mode STREQUAL "hog")
      list(APPEND hogs distributed.${test})
    endif()
  endforeach()
endforeach()
distributed_test(two_runs_one_domain 191 two_runs ${SC}/paper/step.yaml)
distributed_test(different_hash_refused 192 hash ${SC}/paper/step.yaml)
# One run per run id: a second launch, a lone plant and a launch of another scenario on the run
# id of a run under way are refused, the run untouched.
distributed_test(run_id_taken 160 run_id_taken ${SC}/paper/step.yaml)
distributed_test(impostor_road 161 impostor_road ${SC}/paper/step.yaml)
# The example driver on Eclipse Cyclone DDS (examples/cyclone_driver) steers a closed-loop run
# to its end: the plant integrated exactly the commands it says it sent.
distributed_test(cyclone_driver_steers 159 cyclone_driver ${SC}/dlc_closed_loop_60kph.yaml)
distributed_test(driver_killed 193 kill_driver ${SC}/paper/random_C.yaml)
distributed_test(foreign_road_followed 194 foreign_road ${SC}/paper/step.yaml)
# The monitor: completeness against injected faults, SIGKILL mid-run, a late join, replay.
distributed_test(monitor_complete 195 fake_clean ${SC}/paper/step.yaml)
distributed_test(monitor_gap 196 fake_gap ${SC}/paper/step.yaml)
distributed_test(monitor_duplicate 197 fake_duplicate ${SC}/paper/step.yaml)
distributed_test(monitor_reorder 198 fake_reorder ${SC}/paper/step.yaml)
distributed_test(monitor_killed 199 monitor_killed ${SC}/paper/random_C.yaml)
distributed_test(monitor_late_join 200 late_monitor ${SC}/paper/step.yaml)
distributed_test(replay_distributed_recording 201 replay ${SC}/paper/step.yaml)
distributed_test(monitor_restarted 202 monitor_restart ${SC}/paper/step.yaml)
distributed_test(launch_interrupted 203 interrupt ${SC}/paper/step.yaml)
# One run per results folder: a second run into a launch's --out is refused, naming it.
distributed_test(one_folder_per_run 167 one_folder ${SC}/paper/step.yaml)
# roadrig run stopped by a signal: whole rows, failure.json, no earlier verdict beside them.
distributed_test(run_interrupted 168 run_interrupt ${SC}/paper/step.yaml)
# Unicast discovery (the lab profile, --peers).
distributed_test(lab_peers 219 peers ${SC}/paper/pit.yaml)
distributed_test(nan_road_refused 204 nan_road ${SC}/paper/step.yaml)
# Real time, faults and bad samples, two drivers.
distributed_test(realtime_step 205 rt_same ${SC}/paper/step.yaml)
distributed_test(realtime_closed_loop 206 rt_same ${SC}/dlc_closed_loop_60kph.yaml)
distributed_test(realtime_road_killed 207 rt_kill_road ${SC}/paper/step.yaml)
distributed_test(realtime_driver_killed 208 rt_kill_driver ${SC}/paper/step.yaml)
distributed_test(realtime_policy_stop 209 rt_policy_stop ${SC}/paper/step.yaml)
distributed_test(plant_killed 210 plant_killed ${SC}/paper/step.yaml)
distributed_test(realtime_monitor_restarted 211 rt_monitor_restart ${SC}/paper/step.yaml)
distributed_test(bad_samples_refused 212 bad_samples ${SC}/paper/step.yaml)
distributed_test(driver_takeover 213 takeover ${SC}/paper/step.yaml)
distributed_test(monitor_killed_restarted 214 monitor_kill_restart ${SC}/paper/step.yaml)
distributed_test(realtime_plant_killed 215 rt_plant_killed ${SC}/paper/step.yaml)
distributed_test(realtime_bad_samples_refused 216 rt_bad_samples ${SC}/paper/step.yaml)
distributed_test(different_clock_refused 217 clock_mismatch ${SC}/paper/step.yaml)
distributed_test(keyboard_driver 218 keyboard ${SC}/paper/step.yaml)
# Skipped (exit 77, with the reason) where no pseudo-terminal can be made.
set_tests_properties(distributed.keyboard_driver PROPERTIES SKIP_RETURN_CODE 77)
set(realtime_tests distributed.realtime_step distributed.realtime_closed_loop
    distributed.realtime_road_killed distributed.realtime_driver_killed
    distributed.realtime_policy_stop distributed.realtime_monitor_restarted
    distributed.realtime_plant_killed distributed.realtime_bad_samples_refused)
# Timing-sensitive or machine-loading tests run alone: the CPU hog would starve a test running
# beside it, and the kill test measures how fast a vanished peer is noticed.
set_tests_properties(${hogs} distributed.driver_killed distributed.two_runs_one_domain
                     distributed.monitor_late_join distributed.monitor_restarted
                     distributed.monitor_killed_restarted
                     ${realtime_tests} PROPERTIES RUN_SERIAL TRUE)

# docs/ci.md's complete example (examples/ci/test_controller.sh): a controller tested with an
# expect block, JUnit XML; with the Cyclone DDS example driver too where it is built.
add_test(NAME distributed.ci_example
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/ci_example_test.sh $<TARGET_FILE:roadrig>
                 ${ROADRIG_SOURCE_ROOT} ${CMAKE_CURRENT_BINARY_DIR}/ci_example 164
                 "${CYCLONE_DRIVER}")
set_tests_properties(distributed.ci_example PROPERTIES TIMEOUT 300)

# The example driver on Fast DDS (examples/fastdds_driver), built against the installed package
# through find_package(roadrig), steers the closed-loop lane change; domain 165.
add_test(NAME distributed.fastdds_example_driver_steers
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/fastdds_example_test.sh ${CMAKE_BINARY_DIR}
                 ${ROADRIG_SOURCE_ROOT} ${CMAKE_CURRENT_BINARY_DIR}/fastdds_example 165)
set_tests_properties(distributed.fastdds_example_driver_steers PROPERTIES TIMEOUT 600)
