# config: what every layer uses to read its files: the one error type of configuration loading
# (config::ConfigError: file, key, reason), bounded readers of YAML, JSON and text files
# (yaml-cpp, nlohmann-json), and the writer of files that are whole or absent. Outside every
# core.
add_library(roadrig_config STATIC yaml_file.cc json_file.cc text_file.cc whole_file.cc
  folder_lock.cc)
target_include_directories(roadrig_config PUBLIC ${ROADRIG_SOURCE_ROOT})
target_link_libraries(roadrig_config PUBLIC yaml-cpp nlohmann_json::nlohmann_json)
