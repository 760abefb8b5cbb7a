roadrig_test(scenario_test scenario_test.cc)
