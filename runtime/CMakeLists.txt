# runtime: the process layer every role's node/ stands on: the message header helpers, the bus
# (participant, partition per run, typed writers and readers over Fast DDS), the run-control
# protocol (ready, start, end, abort and the start-up barrier), status, pacing of producers.
add_library(roadrig_msg STATIC header.cc)
target_include_directories(roadrig_msg PUBLIC ${ROADRIG_SOURCE_ROOT})
target_link_libraries(roadrig_msg PUBLIC roadrig_types)

# The log of every process (spdlog, asynchronous, on stderr). No Fast DDS: scenario/, sim/,
# report/ and the cli link it as well as the nodes.
add_library(roadrig_log STATIC log.cc)
target_include_directories(roadrig_log PUBLIC ${ROADRIG_SOURCE_ROOT})
target_link_libraries(roadrig_log PUBLIC spdlog::spdlog fmt::fmt)

add_library(roadrig_transport STATIC clock.cc bus.cc dds_bus.cc memory_bus.cc transport.cc
  node_common.cc status.cc launch.cc lifecycle.cc security.cc scheduling.cc known_faults.cc)
target_include_directories(roadrig_transport PUBLIC ${ROADRIG_SOURCE_ROOT})
# Announced in each participant's user data (runtime::Participant::version, roadrig doctor) and
# in every run-control message (RunControl.version).
set_source_files_properties(transport.cc node_common.cc PROPERTIES COMPILE_DEFINITIONS
  ROADRIG_VERSION="${PROJECT_VERSION}+${ROADRIG_GIT_VERSION}")
target_link_libraries(roadrig_transport PUBLIC roadrig_msg roadrig_log PRIVATE OpenSSL::Crypto)

# glibc's __assert_fail defined in the executable, for Fast DDS 2.9.1's known race
# (known_faults.h). An object library: its object is linked whole into each executable that
# lists it, and the executable exports the symbol so that libfastrtps binds to it.
add_library(roadrig_assert_hook OBJECT assert_hook.cc)
target_include_directories(roadrig_assert_hook PUBLIC ${ROADRIG_SOURCE_ROOT})
target_link_libraries(roadrig_assert_hook PUBLIC roadrig_transport)
target_link_options(roadrig_assert_hook INTERFACE "LINKER:--export-dynamic-symbol=__assert_fail")
