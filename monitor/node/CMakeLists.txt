# monitor/node: the monitor process's DDS edge: adapters, its JSON records, the process; it
# records through monitor/recording.
add_library(roadrig_monitor_node STATIC adapters.cc records.cc monitor_node.cc monitor_role.cc)
target_link_libraries(roadrig_monitor_node
  PUBLIC roadrig_runtime roadrig_recording nlohmann_json::nlohmann_json)
# The monitor role as a process, on the Fast DDS bus.
add_library(roadrig_monitor_process STATIC monitor_process.cc)
target_link_libraries(roadrig_monitor_process PUBLIC roadrig_monitor_node roadrig_dds)
