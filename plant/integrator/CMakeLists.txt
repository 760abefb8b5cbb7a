# plant/integrator: RK4 (class A), CVODE (class B), the exchange-contract input source and the
# simulation loop and the exchange stepper that both faces of the plant (roadrig run and the plant
# process) drive.
add_library(roadrig_plant_integrator STATIC rk4.cc cvode.cc exchange_inputs.cc run_support.cc
            simulate.cc stepper.cc)
target_link_libraries(roadrig_plant_integrator
  PUBLIC roadrig_plant_core
  PRIVATE SUNDIALS::cvode_shared SUNDIALS::nvecserial_shared SUNDIALS::sunlinsoldense_shared
          SUNDIALS::sunmatrixdense_shared SUNDIALS::sunnonlinsolfixedpoint_shared)
