# driver/node: the driver process's edge: DDS (adapters, the node) and the person's devices
# (evdev, event files, the raw terminal: human_devices).
add_library(roadrig_driver_node STATIC adapters.cc driver_common.cc open_loop_driver.cc
            answering_driver.cc driver_node.cc human_sources.cc human_devices.cc)
target_link_libraries(roadrig_driver_node PUBLIC roadrig_runtime roadrig_driver_core roadrig_log)
# The driver role as a process, on the Fast DDS bus.
add_library(roadrig_driver_process STATIC driver_process.cc)
target_link_libraries(roadrig_driver_process PUBLIC roadrig_driver_node roadrig_dds)
