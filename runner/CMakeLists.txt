# runner: the in-process face of the plant (analytic inputs, built-in cases, simulation).
add_library(roadrig_runner STATIC profile_inputs.cc cases.cc simulate.cc closed_loop.cc)
target_include_directories(roadrig_runner PUBLIC ${ROADRIG_SOURCE_ROOT})
target_link_libraries(roadrig_runner
  PUBLIC roadrig_plant_integrator roadrig_road_core roadrig_driver_core)
