# monitor/node: the monitor process's DDS edge (adapters so far).
add_library(roadrig_monitor_node STATIC adapters.cc)
target_link_libraries(roadrig_monitor_node PUBLIC roadrig_msg roadrig_monitor_core)
