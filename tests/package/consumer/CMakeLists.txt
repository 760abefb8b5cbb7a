# A project outside roadrig's tree that uses its installed package: the message types and the
# plant core, found with find_package(roadrig) (tests/package/package_test.sh builds it).
cmake_minimum_required(VERSION 3.25)
project(roadrig_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
find_package(roadrig 0.1 REQUIRED)
add_executable(consumer main.cc)
target_link_libraries(consumer PRIVATE roadrig::types roadrig::plant_core)
target_compile_definitions(consumer PRIVATE
  IDL_FILE="${roadrig_IDL_FILE}" QOS_DIR="${roadrig_QOS_DIR}")
