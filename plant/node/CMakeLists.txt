# plant/node: the plant process's DDS edge: adapters, the node, its real-time deadlines.
add_library(roadrig_plant_node STATIC adapters.cc input_admission.cc plant_account.cc
            plant_loop.cc plant_node.cc plant_role.cc realtime.cc state_publisher.cc)
# The plant process takes its inputs from the topics alone: neither road nor driver core here.
target_link_libraries(roadrig_plant_node PUBLIC roadrig_runtime roadrig_plant_integrator)
# The plant role as a process, on the Fast DDS bus.
add_library(roadrig_plant_process STATIC plant_process.cc)
target_link_libraries(roadrig_plant_process PUBLIC roadrig_plant_node roadrig_dds)
