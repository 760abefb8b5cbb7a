# road/node: the road process's DDS edge: adapters, the node.
add_library(roadrig_road_node STATIC adapters.cc road_node.cc road_role.cc)
target_link_libraries(roadrig_road_node PUBLIC roadrig_runtime roadrig_road_core)
# The road role as a process, on the Fast DDS bus.
add_library(roadrig_road_process STATIC road_process.cc)
target_link_libraries(roadrig_road_process PUBLIC roadrig_road_node roadrig_dds)
