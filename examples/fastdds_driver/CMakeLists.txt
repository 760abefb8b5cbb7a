# An example driver process on Fast DDS, built as another project would build it: against the
# installed roadrig package (find_package(roadrig): the topic types, the QoS files), not against
# roadrig's source tree. tests/distributed/fastdds_example_test.sh installs roadrig into a prefix,
# builds this with CMAKE_PREFIX_PATH=PREFIX, and runs it in the driver's role.
cmake_minimum_required(VERSION 3.25)
project(roadrig_fastdds_driver LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
# The same bits in every process: no contraction of a*b+c into an FMA (docs/architecture.md).
add_compile_options(-ffp-contract=off)
find_package(roadrig 0.1 REQUIRED)
add_executable(fastdds_driver fastdds_driver.cc)
target_link_libraries(fastdds_driver PRIVATE roadrig::types)
# The QoS profiles the roadrig processes use, as installed (local.xml): the example loads them.
target_compile_definitions(fastdds_driver PRIVATE ROADRIG_QOS_FILE="${roadrig_QOS_DIR}/local.xml")
