# cli: the one roadrig binary (build/bin/roadrig) and its subcommands.
# The four roles as a scenario configures them (roles.h): shared by the binary and the tests
# that run the roles in one process.
add_library(roadrig_roles STATIC roles.cc)
target_include_directories(roadrig_roles PUBLIC ${ROADRIG_SOURCE_ROOT})
target_link_libraries(roadrig_roles PUBLIC roadrig_sim roadrig_plant_config roadrig_plant_node
  roadrig_road_node roadrig_driver_node roadrig_monitor_node)
add_executable(roadrig main.cc data_files.cc commands.cc case_command.cc run_command.cc replay_command.cc progress.cc sweep_command.cc node_commands.cc
  doctor_command.cc security_command.cc security_documents.cc describe_command.cc check_command.cc)
target_include_directories(roadrig PRIVATE ${ROADRIG_SOURCE_ROOT})
# No path of the source tree is compiled in: the binary finds its data next to itself
# (cli/data_files.h: PREFIX/share/roadrig installed, build/share/roadrig in the build tree).
target_compile_definitions(roadrig PRIVATE
  ROADRIG_VERSION="${PROJECT_VERSION}+${ROADRIG_GIT_VERSION}")
target_link_libraries(roadrig PRIVATE roadrig_roles roadrig_plant_process roadrig_road_process
  roadrig_driver_process roadrig_monitor_process roadrig_log roadrig_assert_hook CLI11::CLI11)
# The figures: `roadrig plot` and `roadrig report`, gnuplot run as a child process.
target_sources(roadrig PRIVATE plot_command.cc report_command.cc)
target_link_libraries(roadrig PRIVATE roadrig_report)
