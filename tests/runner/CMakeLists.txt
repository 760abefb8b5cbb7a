roadrig_test(runner_scenario_test scenario_test.cc)
roadrig_test(runner_sweep_test sweep_test.cc)
