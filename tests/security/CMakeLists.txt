# DDS Security with real processes (docs/security.md): a lab's folder from roadrig security
# init, secured runs equal to roadrig run, and what a participant without the lab's credentials
# (plain Fast DDS, and Eclipse Cyclone DDS) gets and changes: nothing. Each test has its own
# domain id (150-158, 162, 166) and run ids.
set(SEC ${CMAKE_CURRENT_SOURCE_DIR}/security_test.sh)
set(SC ${ROADRIG_SOURCE_ROOT}/scenarios)
add_executable(intruder intruder.cc)
target_include_directories(intruder PRIVATE ${ROADRIG_SOURCE_ROOT})
target_link_libraries(intruder PRIVATE roadrig_dds roadrig_log)

# The Cyclone DDS reader (Debian's cyclonedds-dev; deploy/setup --test installs it), its types
# made from idl/roadrig.idl by Cyclone's idlc.
find_package(CycloneDDS CONFIG QUIET)
set(CYCLONE_READER "")
if(CycloneDDS_FOUND)
  enable_language(C)
  idlc_generate(TARGET roadrig_cyclone_types FILES ${ROADRIG_SOURCE_ROOT}/idl/roadrig.idl)
  add_executable(cyclone_reader cyclone_reader.c)
  target_link_libraries(cyclone_reader PRIVATE roadrig_cyclone_types CycloneDDS::ddsc)
  set(CYCLONE_READER $<TARGET_FILE:cyclone_reader>)
else()
  message(STATUS "Cyclone DDS not found: security.cyclone_reader_gets_nothing is skipped "
                 "(deploy/setup --test installs cyclonedds-dev)")
endif()

function(security_test name domain mode scenario)
  add_test(NAME security.${name}
           COMMAND ${SEC} $<TARGET_FILE:roadrig> ${ROADRIG_SOURCE_ROOT}
                   ${CMAKE_CURRENT_BINARY_DIR}/${name} ${domain} ${mode} ${scenario}
                   $<TARGET_FILE:intruder> "${CYCLONE_READER}")
  set_tests_properties(security.${name} PROPERTIES TIMEOUT 300 SKIP_RETURN_CODE 77)
endfunction()
security_test(init_checks 150 init_checks ${SC}/paper/step.yaml)
security_test(secured_equals_run 151 same ${SC}/paper/step.yaml)
security_test(closed_loop_secured_equals_run 152 same ${SC}/dlc_closed_loop_60kph.yaml)
security_test(fastdds_reader_gets_nothing 153 fastdds_reader ${SC}/paper/step.yaml)
security_test(cyclone_reader_gets_nothing 154 cyclone_reader ${SC}/paper/step.yaml)
security_test(unauthenticated_driver_changes_nothing 155 intruding_driver ${SC}/paper/step.yaml)
security_test(driver_cannot_write_state 156 driver_writes_state ${SC}/paper/step.yaml)
security_test(refused_participants 157 refusals ${SC}/paper/step.yaml)
security_test(added_driver_steers 158 added_driver ${SC}/paper/step.yaml)
security_test(paused_at_the_barrier_starts 162 paused ${SC}/paper/step.yaml)
security_test(unheard_plant_monitor_joins_again 166 rejoined ${SC}/paper/step.yaml)
