# driver/node: the driver process's DDS edge (adapters so far).
add_library(roadrig_driver_node STATIC adapters.cc)
target_link_libraries(roadrig_driver_node PUBLIC roadrig_msg)
