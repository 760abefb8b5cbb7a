# monitor/node: the monitor process's DDS edge: adapters, its JSON records, the process; it
# records through monitor/recording.
add_library(roadrig_monitor_node STATIC adapters.cc records.cc monitor_node.cc)
target_link_libraries(roadrig_monitor_node
  PUBLIC roadrig_transport roadrig_recording nlohmann_json::nlohmann_json)
