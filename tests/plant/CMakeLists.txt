roadrig_test(plant_model_test core/model_test.cc)
roadrig_test(plant_tyre_test core/tyre_test.cc)
roadrig_test(plant_linearization_test core/linearization_test.cc)
roadrig_test(plant_steady_state_test core/steady_state_test.cc)
roadrig_test(plant_energy_symmetry_test core/energy_symmetry_test.cc)
roadrig_test(plant_reference_runs_test integrator/reference_runs_test.cc)
roadrig_test(plant_integrator_test integrator/integrator_test.cc)
roadrig_test(plant_stepper_test integrator/stepper_test.cc)
roadrig_test(plant_config_test config/vehicle_params_test.cc)
# Counts heap allocations through a replaced global operator new: its own binary.
roadrig_test(plant_allocation_test core/allocation_test.cc)
add_test(NAME plant.core_depends_on_eigen_only
         COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${ROADRIG_SOURCE_ROOT}
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/core/dependencies.cmake)
roadrig_test(plant_node_step_buffer_test node/step_buffer_test.cc)
roadrig_test(plant_node_input_gate_test node/input_gate_test.cc)
target_link_libraries(plant_node_input_gate_test PRIVATE roadrig_plant_node)
# The three parts of the plant's loop, each alone on the in-memory bus.
foreach(part plant_account input_admission state_publisher)
  roadrig_test(plant_node_${part}_test node/${part}_test.cc)
  target_link_libraries(plant_node_${part}_test PRIVATE roadrig_plant_node roadrig_memory_bus)
endforeach()
add_test(NAME plant.node_links_no_road_or_driver
         COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${ROADRIG_SOURCE_ROOT}
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/node/dependencies.cmake)
