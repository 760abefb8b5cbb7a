roadrig_test(road_pit_test pit_test.cc)
