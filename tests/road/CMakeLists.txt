roadrig_test(road_pit_test core/pit_test.cc)
roadrig_test(road_random_road_test core/random_road_test.cc)
