# road/node: the road process's DDS edge: adapters, the node.
add_library(roadrig_road_node STATIC adapters.cc road_node.cc)
target_link_libraries(roadrig_road_node PUBLIC roadrig_transport roadrig_road_core)
