# driver/core: steering profiles (docs/model.md 8.4) and a human driver's input (calibration,
# decoding of event records and keyboard bytes, replay by simulation time). Pure: the standard
# library only; the Linux evdev, uinput and termios calls are driver/node's (human_devices).
add_library(roadrig_driver_core STATIC steering.cc path_follower.cc table.cc human_input.cc)
target_include_directories(roadrig_driver_core PUBLIC ${ROADRIG_SOURCE_ROOT})
roadrig_pure_core(roadrig_driver_core ${CMAKE_CURRENT_SOURCE_DIR})
