# Google Benchmark programs. Run: build/bin/plant_bench (see README, "Performance").
add_executable(plant_bench plant_bench.cc)
target_include_directories(plant_bench PRIVATE ${ROADRIG_SOURCE_ROOT})
target_compile_definitions(plant_bench PRIVATE ROADRIG_SOURCE_DIR="${ROADRIG_SOURCE_ROOT}")
target_link_libraries(plant_bench PRIVATE roadrig_runner roadrig_plant_config benchmark::benchmark)
add_executable(sweep_bench sweep_bench.cc)
target_include_directories(sweep_bench PRIVATE ${ROADRIG_SOURCE_ROOT})
target_compile_definitions(sweep_bench PRIVATE ROADRIG_SOURCE_DIR="${ROADRIG_SOURCE_ROOT}")
target_link_libraries(sweep_bench PRIVATE roadrig_runner benchmark::benchmark)
