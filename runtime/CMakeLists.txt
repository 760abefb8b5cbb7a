# runtime: the process layer every role's node/ stands on, in libraries cut along the seam
# (docs/architecture.md, "Libraries"):
#   roadrig_msg         the message header helpers (the IDL types, no DDS)
#   roadrig_log         every process's log (spdlog)
#   roadrig_runtime     the bus interface, the clock, the lifecycle, the control channel, status,
#                       scheduling and launch: no Fast DDS, neither included nor linked
#   roadrig_memory_bus  the in-memory bus on a simulated clock (tests)
#   roadrig_security    checking a lab's DDS Security folder (OpenSSL)
#   roadrig_dds         the Fast DDS bus and a role as a process (runtime/process.h)
add_library(roadrig_msg STATIC header.cc)
target_include_directories(roadrig_msg PUBLIC ${ROADRIG_SOURCE_ROOT})
target_link_libraries(roadrig_msg PUBLIC roadrig_idl_types)

# No Fast DDS: scenario/, sim/, report/ and the cli link it as well as the nodes.
add_library(roadrig_log STATIC log.cc)
target_include_directories(roadrig_log PUBLIC ${ROADRIG_SOURCE_ROOT})
target_link_libraries(roadrig_log PUBLIC spdlog::spdlog fmt::fmt)

add_library(roadrig_runtime STATIC clock.cc node_common.cc control.cc plant_admission.cc
  joiner_binding.cc status.cc launch.cc lifecycle.cc scheduling.cc)
target_include_directories(roadrig_runtime PUBLIC ${ROADRIG_SOURCE_ROOT})
# Announced in every run-control message (RunControl.version).
set_source_files_properties(control.cc PROPERTIES COMPILE_DEFINITIONS
  ROADRIG_VERSION="${PROJECT_VERSION}+${ROADRIG_GIT_VERSION}")
target_link_libraries(roadrig_runtime PUBLIC roadrig_msg roadrig_log)

add_library(roadrig_memory_bus STATIC memory_bus.cc)
target_link_libraries(roadrig_memory_bus PUBLIC roadrig_runtime)

add_library(roadrig_security STATIC security.cc)
target_include_directories(roadrig_security PUBLIC ${ROADRIG_SOURCE_ROOT})
target_link_libraries(roadrig_security PRIVATE OpenSSL::Crypto)

add_library(roadrig_dds STATIC transport.cc dds_bus.cc process.cc)
# Announced in each participant's user data (runtime::Participant::version, roadrig doctor).
set_source_files_properties(transport.cc PROPERTIES COMPILE_DEFINITIONS
  ROADRIG_VERSION="${PROJECT_VERSION}+${ROADRIG_GIT_VERSION}")
target_link_libraries(roadrig_dds PUBLIC roadrig_runtime roadrig_security roadrig_types)

# glibc's __assert_fail defined in the executable, for Fast DDS 2.9.1's known race
# (known_faults.h, fastdds_known_race.cc: off with any other Fast DDS). An object library: its object is linked whole into each executable that
# lists it, and the executable exports the symbol so that libfastrtps binds to it.
add_library(roadrig_assert_hook OBJECT fastdds_known_race.cc)
target_include_directories(roadrig_assert_hook PUBLIC ${ROADRIG_SOURCE_ROOT})
target_link_libraries(roadrig_assert_hook PUBLIC roadrig_dds)
target_link_options(roadrig_assert_hook INTERFACE "LINKER:--export-dynamic-symbol=__assert_fail")
find_package(fastrtps REQUIRED)
if(NOT fastrtps_VERSION VERSION_EQUAL 2.9.1)
  message(WARNING "Fast DDS ${fastrtps_VERSION}: the workaround for Fast DDS 2.9.1's known race "
                  "(runtime/fastdds_known_race.cc) recognizes nothing; its assertion aborts")
endif()
