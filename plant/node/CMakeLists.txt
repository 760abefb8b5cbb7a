# plant/node: the plant process's DDS edge (adapters so far).
add_library(roadrig_plant_node STATIC adapters.cc plant_node.cc)
target_link_libraries(roadrig_plant_node PUBLIC roadrig_transport roadrig_runner)
