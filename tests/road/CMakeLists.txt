roadrig_test(road_pit_test core/pit_test.cc)
roadrig_test(road_random_road_test core/random_road_test.cc)
# road/node's role alone, against a fake plant on the in-memory bus.
roadrig_test(road_role_test node/road_role_test.cc)
target_link_libraries(road_role_test PRIVATE roadrig_road_node roadrig_memory_bus)
