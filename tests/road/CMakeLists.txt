roadrig_test(road_pit_test pit_test.cc)
roadrig_test(road_random_road_test random_road_test.cc)
