# Distributed runs: the four real processes over real Fast DDS, each test on its own domain id.
set(DIST ${CMAKE_CURRENT_SOURCE_DIR}/distributed_test.sh)
set(SC ${ROADRIG_SOURCE_ROOT}/scenarios)
# A road process of another author (tests/distributed/foreign_road.cc).
add_executable(foreign_road foreign_road.cc)
target_include_directories(foreign_road PRIVATE ${ROADRIG_SOURCE_ROOT})
target_link_libraries(foreign_road PRIVATE roadrig_road_node roadrig_runner)

function(distributed_test name domain mode scenario)
  add_test(NAME distributed.${name}
           COMMAND ${DIST} $<TARGET_FILE:roadrig> ${ROADRIG_SOURCE_ROOT}
                   ${CMAKE_CURRENT_BINARY_DIR}/${name} ${domain} ${mode} ${scenario}
                   $<TARGET_FILE:foreign_road>)
  set_tests_properties(distributed.${name} PROPERTIES TIMEOUT 300)
endfunction()
distributed_test(step 171 launch ${SC}/paper/step.yaml)
distributed_test(pit 172 launch ${SC}/paper/pit.yaml)
distributed_test(random_C 173 launch ${SC}/paper/random_C.yaml)
distributed_test(closed_loop 174 launch ${SC}/dlc_closed_loop_60kph.yaml)
distributed_test(step_shm_only 175 shm ${SC}/paper/step.yaml)
distributed_test(step_udp_only 176 udp ${SC}/paper/step.yaml)
distributed_test(closed_loop_udp_only 177 udp ${SC}/dlc_closed_loop_60kph.yaml)
distributed_test(step_reverse_order 178 reverse ${SC}/paper/step.yaml)
distributed_test(closed_loop_reverse_order 179 reverse ${SC}/dlc_closed_loop_60kph.yaml)
distributed_test(pit_under_cpu_hog 180 hog ${SC}/paper/pit.yaml)
distributed_test(two_runs_one_domain 181 two_runs ${SC}/paper/step.yaml)
distributed_test(different_hash_refused 182 hash ${SC}/paper/step.yaml)
distributed_test(driver_killed 183 kill_driver ${SC}/paper/random_C.yaml)
distributed_test(foreign_road_followed 184 foreign_road ${SC}/paper/step.yaml)
# Timing-sensitive or machine-loading tests run alone: the CPU hog would starve a test running
# beside it, and the kill test measures how fast a vanished peer is noticed.
set_tests_properties(distributed.pit_under_cpu_hog distributed.driver_killed
                     distributed.two_runs_one_domain PROPERTIES RUN_SERIAL TRUE)
