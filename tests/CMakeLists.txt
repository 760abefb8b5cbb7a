# Tests mirror the source tree. Each suite is one GoogleTest binary; gtest_discover_tests makes
# every case its own ctest test, so that `ctest -j` spreads them over the cores.
function(roadrig_test name)
  add_executable(${name} ${ARGN})
  target_include_directories(${name} PRIVATE ${ROADRIG_SOURCE_ROOT})
  target_compile_definitions(${name} PRIVATE ROADRIG_SOURCE_DIR="${ROADRIG_SOURCE_ROOT}")
  target_link_libraries(${name} PRIVATE roadrig_runner roadrig_plant_config GTest::gtest_main)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
endfunction()

add_subdirectory(idl)
add_subdirectory(plant)
add_subdirectory(road)
add_subdirectory(driver)
add_subdirectory(runner)
add_subdirectory(monitor)
add_subdirectory(cli)
add_subdirectory(distributed)
