# plant/core: the 9-DOF model. Links Eigen only (no I/O, no logging, no DDS).
add_library(roadrig_plant_core STATIC model.cc metrics.cc)
target_include_directories(roadrig_plant_core PUBLIC $<BUILD_INTERFACE:${ROADRIG_SOURCE_ROOT}>
                                                 $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(roadrig_plant_core PUBLIC Eigen3::Eigen)
roadrig_pure_core(roadrig_plant_core ${CMAKE_CURRENT_SOURCE_DIR})
# Installed and exported as roadrig::plant_core (cmake/RoadrigPackage.cmake), as
# <roadrig/plant/core/model.h>: its headers include each other by their file names, so that they
# resolve beside each other under that prefix as in the source tree.
set_target_properties(roadrig_plant_core PROPERTIES EXPORT_NAME plant_core)
add_library(roadrig::plant_core ALIAS roadrig_plant_core)
install(FILES metrics.h model.h params.h state.h tyre.h
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/roadrig/plant/core)
