# plant/integrator: RK4 (class A), CVODE (class B) and the exchange-contract input source.
add_library(roadrig_plant_integrator STATIC rk4.cc cvode.cc exchange_inputs.cc)
target_link_libraries(roadrig_plant_integrator
  PUBLIC roadrig_plant_core
  PRIVATE SUNDIALS::cvode_shared SUNDIALS::nvecserial_shared SUNDIALS::sunlinsoldense_shared
          SUNDIALS::sunmatrixdense_shared SUNDIALS::sunnonlinsolfixedpoint_shared)
