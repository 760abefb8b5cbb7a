# plant/config: YAML parameter files and their validation (outside the core: yaml-cpp).
add_library(roadrig_plant_config STATIC vehicle_params.cc yaml_file.cc)
target_link_libraries(roadrig_plant_config PUBLIC roadrig_plant_core yaml-cpp)
