roadrig_test(sim_sweep_test sweep_test.cc)
roadrig_test(sim_closed_loop_test closed_loop_test.cc)
