# runner: the in-process face of the plant (analytic inputs, built-in cases, simulation).
add_library(roadrig_runner STATIC profile_inputs.cc cases.cc replay.cc closed_loop.cc scenario.cc run.cc sweep.cc)
target_include_directories(roadrig_runner PUBLIC ${ROADRIG_SOURCE_ROOT})
target_link_libraries(roadrig_runner
  PUBLIC roadrig_plant_integrator roadrig_plant_config roadrig_road_core roadrig_driver_core
  PRIVATE OpenSSL::Crypto)
target_link_libraries(roadrig_runner PUBLIC roadrig_monitor_core)
target_compile_definitions(roadrig_runner PRIVATE
  ROADRIG_VERSION="${PROJECT_VERSION}+${ROADRIG_GIT_VERSION}")
# The paper report (report.h): figures, tables and the verdicts of MODEL.md 11.7, as text.
add_library(roadrig_report STATIC report.cc)
target_link_libraries(roadrig_report PUBLIC roadrig_runner)
