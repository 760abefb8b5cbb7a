# driver/node: the driver process's DDS edge (adapters so far).
add_library(roadrig_driver_node STATIC adapters.cc driver_node.cc human_sources.cc)
target_link_libraries(roadrig_driver_node PUBLIC roadrig_transport roadrig_driver_core roadrig_log)
