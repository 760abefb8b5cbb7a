# driver/core: steering profiles (MODEL.md 8.4) and a human driver's input. Pure: the standard
# library only; human_input.cc also wraps the Linux evdev and termios calls at its edge.
add_library(roadrig_driver_core STATIC steering.cc path_follower.cc table.cc human_input.cc)
target_include_directories(roadrig_driver_core PUBLIC ${ROADRIG_SOURCE_ROOT})
