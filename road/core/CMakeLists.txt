# road/core: road profile generators (docs/model.md 8). Pure: the standard library only.
add_library(roadrig_road_core STATIC pit.cc random_road.cc profile_road.cc)
target_include_directories(roadrig_road_core PUBLIC ${ROADRIG_SOURCE_ROOT})
roadrig_pure_core(roadrig_road_core ${CMAKE_CURRENT_SOURCE_DIR})
