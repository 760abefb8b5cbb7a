roadrig_test(driver_steering_test core/steering_test.cc)
roadrig_test(driver_path_follower_test core/path_follower_test.cc)
# driver/core human input, pure (no device, file or terminal).
roadrig_test(driver_human_input_test core/human_input_test.cc)
# driver/node's devices: event files, evdev through uinput, the raw terminal.
roadrig_test(driver_human_devices_test node/human_devices_test.cc)
target_link_libraries(driver_human_devices_test PRIVATE roadrig_driver_node)
# driver/node's two roles alone, each against a fake plant on the in-memory bus.
roadrig_test(driver_roles_test node/roles_test.cc)
target_link_libraries(driver_roles_test PRIVATE roadrig_driver_node roadrig_memory_bus)
