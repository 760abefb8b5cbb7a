# scenario: the configuration layer every process loads: the scenario schema and its overrides,
# the input profiles it describes (road under each wheel, steering), the paper's built-in cases,
# and the parameter hash of a resolved scenario.
add_library(roadrig_scenario STATIC scenario.cc profile_inputs.cc cases.cc expect.cc)
target_include_directories(roadrig_scenario PUBLIC ${ROADRIG_SOURCE_ROOT})
target_link_libraries(roadrig_scenario
  PUBLIC roadrig_plant_integrator roadrig_plant_config roadrig_road_core roadrig_driver_core
         nlohmann_json::nlohmann_json
  PRIVATE roadrig_monitor_core OpenSSL::Crypto)
