# monitor/node: the monitor process's DDS edge (adapters so far).
add_library(roadrig_monitor_node STATIC adapters.cc monitor_node.cc)
target_link_libraries(roadrig_monitor_node PUBLIC roadrig_transport roadrig_monitor_core)
