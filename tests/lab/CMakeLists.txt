# Runs across three hosts made of network namespaces (lab_test.sh creates and removes them; root
# only, else skipped with the reason): plant, road and driver, monitor on hosts of their own,
# found by --peers. Each test has its own number (its namespaces and subnet), run id and domain.
set(LAB ${CMAKE_CURRENT_SOURCE_DIR}/lab_test.sh)
set(SC ${ROADRIG_SOURCE_ROOT}/scenarios)
function(lab_test name id mode scenario)
  add_test(NAME lab.${name}
           COMMAND ${LAB} $<TARGET_FILE:roadrig> ${ROADRIG_SOURCE_ROOT}
                   ${CMAKE_CURRENT_BINARY_DIR}/${name} ${id} ${mode} ${scenario})
  set_tests_properties(lab.${name} PROPERTIES TIMEOUT 300 SKIP_RETURN_CODE 77)
endfunction()
lab_test(pit 220 same ${SC}/paper/pit.yaml)
lab_test(closed_loop 221 same ${SC}/dlc_closed_loop_60kph.yaml)
lab_test(pit_10pct_loss 222 loss ${SC}/paper/pit.yaml)
lab_test(closed_loop_10pct_loss 223 loss ${SC}/dlc_closed_loop_60kph.yaml)
lab_test(monitor_host_down 224 monitor_host_down ${SC}/paper/step.yaml)
lab_test(road_host_down 235 road_host_down ${SC}/paper/step.yaml)
lab_test(road_killed 226 kill_road ${SC}/paper/step.yaml)
lab_test(driver_killed 231 kill_driver ${SC}/paper/step.yaml)
lab_test(plant_killed 232 kill_plant ${SC}/paper/step.yaml)
lab_test(monitor_killed 233 kill_monitor ${SC}/paper/step.yaml)
lab_test(plant_host_down 234 plant_host_down ${SC}/paper/step.yaml)
lab_test(mistyped_peer 227 mistyped_peer ${SC}/paper/step.yaml)
lab_test(realtime 228 realtime ${SC}/paper/step.yaml)
lab_test(doctor 225 doctor ${SC}/paper/step.yaml)
lab_test(discovery_server 230 discovery_server ${SC}/paper/pit.yaml)
lab_test(secured 236 secured ${SC}/dlc_closed_loop_60kph.yaml)
# The kill's timing and real time run alone.
set_tests_properties(lab.road_killed lab.driver_killed lab.plant_killed lab.monitor_killed
                     lab.realtime lab.secured PROPERTIES RUN_SERIAL TRUE)
