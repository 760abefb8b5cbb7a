# driver/core: steering profiles (MODEL.md 8.4). Pure: the standard library only.
add_library(roadrig_driver_core STATIC steering.cc path_follower.cc table.cc)
target_include_directories(roadrig_driver_core PUBLIC ${ROADRIG_SOURCE_ROOT})
