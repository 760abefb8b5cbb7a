roadrig_test(idl_adapters_test adapters_test.cc)
target_link_libraries(idl_adapters_test PRIVATE roadrig_plant_node roadrig_monitor_node
                      roadrig_road_node roadrig_driver_node)
roadrig_test(idl_qos_test qos_test.cc)
target_link_libraries(idl_qos_test PRIVATE roadrig_types)
roadrig_test(idl_transport_test transport_test.cc)
target_link_libraries(idl_transport_test PRIVATE roadrig_transport roadrig_msg)
roadrig_test(idl_histogram_test histogram_test.cc)
