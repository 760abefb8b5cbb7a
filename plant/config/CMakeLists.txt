# plant/config: YAML parameter files and their validation, and the reading of the JSON files the
# project writes (outside the core: yaml-cpp, nlohmann-json). run_settings.h is header only (plain
# structs, nothing to link): the scenario layer and the plant process share it.
add_library(roadrig_plant_config STATIC vehicle_params.cc yaml_file.cc json_file.cc
  text_file.cc)
target_link_libraries(roadrig_plant_config
  PUBLIC roadrig_plant_core yaml-cpp nlohmann_json::nlohmann_json)
