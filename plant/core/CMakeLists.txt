# plant/core: the 9-DOF model. Links Eigen only (no I/O, no logging, no DDS).
add_library(roadrig_plant_core STATIC model.cc metrics.cc)
target_include_directories(roadrig_plant_core PUBLIC ${ROADRIG_SOURCE_ROOT})
target_link_libraries(roadrig_plant_core PUBLIC Eigen3::Eigen)
roadrig_pure_core(roadrig_plant_core ${CMAKE_CURRENT_SOURCE_DIR})
