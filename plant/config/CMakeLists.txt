# plant/config: the vehicle's YAML parameter file and its validation (outside the core: yaml-cpp),
# on the project's file readers (config/). run_settings.h is header only (plain structs, nothing
# to link): the scenario layer and the plant process share it.
add_library(roadrig_plant_config STATIC vehicle_params.cc)
target_link_libraries(roadrig_plant_config PUBLIC roadrig_plant_core roadrig_config)
