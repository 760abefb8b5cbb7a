roadrig_test(runtime_adapters_test adapters_test.cc)
target_link_libraries(runtime_adapters_test PRIVATE roadrig_types roadrig_plant_node roadrig_monitor_node
                      roadrig_road_node roadrig_driver_node)
roadrig_test(runtime_qos_test qos_test.cc)
target_link_libraries(runtime_qos_test PRIVATE roadrig_types)
roadrig_test(runtime_transport_test transport_test.cc)
target_link_libraries(runtime_transport_test PRIVATE roadrig_dds roadrig_msg)
roadrig_test(runtime_histogram_test histogram_test.cc)
roadrig_test(runtime_vanish_watch_test vanish_watch_test.cc)
target_link_libraries(runtime_vanish_watch_test PRIVATE roadrig_runtime)
# Fast DDS's parser forgives XML that is not well formed (a "--" inside a comment, say); other
# tools that read the profiles (xmllint, editors, another vendor's loader) do not.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
foreach(file local lab)
  add_test(NAME QosProfiles.${file}_is_well_formed_xml
           COMMAND ${Python3_EXECUTABLE} -c
                   "import sys, xml.etree.ElementTree as E; E.parse(sys.argv[1])"
                   ${ROADRIG_SOURCE_ROOT}/deploy/qos/${file}.xml)
endforeach()
# The four roles in one process over the in-memory bus, on the simulated clock.
roadrig_test(runtime_memory_run_test memory_run_test.cc)
target_link_libraries(runtime_memory_run_test PRIVATE roadrig_roles roadrig_memory_bus
                      nlohmann_json::nlohmann_json)
target_compile_definitions(runtime_memory_run_test PRIVATE ROADRIG_BIN="$<TARGET_FILE:roadrig>")
add_dependencies(runtime_memory_run_test roadrig)
roadrig_test(runtime_log_test log_test.cc)
target_link_libraries(runtime_log_test PRIVATE roadrig_log)
roadrig_test(runtime_scheduling_test scheduling_test.cc)
target_link_libraries(runtime_scheduling_test PRIVATE roadrig_runtime)
# Fast DDS 2.9.1's known race (runtime/known_faults.h), its assertion failed by a shared library.
add_library(roadrig_assert_probe SHARED assert_probe.cc)
roadrig_test(runtime_known_faults_test known_faults_test.cc)
target_link_libraries(runtime_known_faults_test PRIVATE roadrig_assert_hook roadrig_assert_probe)
# Fast DDS's assertions in the binary every process runs reach its __assert_fail: the dynamic
# linker's own account of the binding (every symbol bound at start).
add_test(NAME KnownFastDdsRace.LibfastrtpsBindsToTheRoadrigBinarysAssertFail
         COMMAND sh -c "LD_BIND_NOW=1 LD_DEBUG=bindings \"$1\" --version 2>&1 >/dev/null | grep -q 'libfastrtps[^ ]* .* to [^ ]*roadrig .*__assert_fail'" sh
                 $<TARGET_FILE:roadrig>)
roadrig_test(runtime_lifecycle_test lifecycle_test.cc)
roadrig_test(runtime_control_test control_test.cc)
target_link_libraries(runtime_control_test PRIVATE roadrig_memory_bus)
target_link_libraries(runtime_lifecycle_test PRIVATE roadrig_memory_bus)
# The seam holds at compile and link time: the runtime without Fast DDS, the in-memory bus, the
# four roles and the in-memory run of them read no Fast DDS header (ninja's record of what the
# compiler read) and the in-memory run needs no Fast DDS library. The Fast DDS bus's own objects
# are found to include it, so that the check is seen to see.
set(ROADRIG_SEAM_CHECK ${CMAKE_CURRENT_SOURCE_DIR}/seam_check.cmake)
if(CMAKE_GENERATOR MATCHES "Ninja")
  set(seam_objects "")
  foreach(target roadrig_runtime roadrig_memory_bus roadrig_plant_node roadrig_road_node
                 roadrig_driver_node roadrig_monitor_node runtime_memory_run_test)
    list(APPEND seam_objects "$<TARGET_OBJECTS:${target}>")
  endforeach()
  add_test(NAME Seam.RolesAndLifecycleIncludeNoFastDds
           COMMAND ${CMAKE_COMMAND} -DMODE=includes -DBUILD_DIR=${CMAKE_BINARY_DIR}
                   "-DOBJECTS=$<JOIN:${seam_objects},|>" -P ${ROADRIG_SEAM_CHECK})
  add_test(NAME Seam.TheFastDdsBusIsSeenToIncludeFastDds
           COMMAND ${CMAKE_COMMAND} -DMODE=includes -DBUILD_DIR=${CMAKE_BINARY_DIR}
                   "-DOBJECTS=$<JOIN:$<TARGET_OBJECTS:roadrig_dds>,|>" -DEXPECT=found
                   -P ${ROADRIG_SEAM_CHECK})
endif()
add_test(NAME Seam.MemoryRunTestLinksNoFastDds
         COMMAND ${CMAKE_COMMAND} -DMODE=links -DBINARY=$<TARGET_FILE:runtime_memory_run_test>
                 -P ${ROADRIG_SEAM_CHECK})
add_test(NAME Seam.TheRoadrigBinaryIsSeenToLinkFastDds
         COMMAND ${CMAKE_COMMAND} -DMODE=links -DBINARY=$<TARGET_FILE:roadrig> -DEXPECT=found
                 -P ${ROADRIG_SEAM_CHECK})
# runtime/bus.h's contract, the same cases on the in-memory bus and on Fast DDS over the
# project's QoS file (Fast DDS domains 10-19, one per case).
roadrig_test(runtime_bus_contract_test bus_contract_test.cc)
target_link_libraries(runtime_bus_contract_test PRIVATE roadrig_memory_bus roadrig_dds)
target_compile_definitions(runtime_bus_contract_test PRIVATE
                           ROADRIG_LOCAL_QOS="${ROADRIG_SOURCE_ROOT}/deploy/qos/local.xml")
# The topic table (runtime/topics.h) is the one place of each topic's name, profiles and QoS
# contract; the Fast DDS profiles of deploy/qos must say what it says, and the check must see a
# profile that does not (the driver topic's ownership made shared).
add_executable(topic_table topic_table.cc)
target_link_libraries(topic_table PRIVATE roadrig_idl_types)
target_include_directories(topic_table PRIVATE ${ROADRIG_SOURCE_ROOT})
foreach(file local lab)
  add_test(NAME TopicTable.QosProfilesOf_${file}_AgreeWithIt
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/topic_qos.py
                   $<TARGET_FILE:topic_table> ${ROADRIG_SOURCE_ROOT}/deploy/qos/${file}.xml)
endforeach()
add_test(NAME TopicTable.AProfileThatDisagreesIsNamed
         COMMAND sh -c "sed 's/EXCLUSIVE/SHARED/' \"$2\" > \"$3\" && \"$0\" \"$1\" \"$4\" \"$3\""
                 ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/topic_qos.py
                 ${ROADRIG_SOURCE_ROOT}/deploy/qos/local.xml
                 ${CMAKE_CURRENT_BINARY_DIR}/qos_driver_shared.xml $<TARGET_FILE:topic_table>)
set_tests_properties(TopicTable.AProfileThatDisagreesIsNamed PROPERTIES PASS_REGULAR_EXPRESSION
  "topic driver, data_writer profile 'roadrig_driver_writer': qos/ownership/kind is 'SHARED'")
