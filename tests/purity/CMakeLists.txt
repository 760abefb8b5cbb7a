# The purity check that the build runs on every core (cmake/check_purity.cmake), run on fixture
# folders: it refuses a device header and a Fast DDS header, naming file, line and header, and
# accepts a folder that is pure.
add_test(NAME purity.check_refuses_a_device_header
         COMMAND ${CMAKE_COMMAND} -DDIR=${CMAKE_CURRENT_SOURCE_DIR}/bad_core -DCORE=bad_core
                 -P ${ROADRIG_PURITY_SCRIPT})
set_tests_properties(purity.check_refuses_a_device_header PROPERTIES PASS_REGULAR_EXPRESSION
  "bad_core/device_reader\\.cc:2: includes <linux/input\\.h>")
add_test(NAME purity.check_refuses_fast_dds
         COMMAND ${CMAKE_COMMAND} -DDIR=${CMAKE_CURRENT_SOURCE_DIR}/bad_dds_core -DCORE=bad_dds_core
                 -P ${ROADRIG_PURITY_SCRIPT})
set_tests_properties(purity.check_refuses_fast_dds PROPERTIES PASS_REGULAR_EXPRESSION
  "bad_dds_core/participant\\.h:4: includes <fastdds/dds/domain/DomainParticipant\\.hpp>: Fast DDS")
# And the two refusals are the checker's verdict, not any error: a pure folder passes (exit 0).
add_test(NAME purity.check_accepts_a_pure_core
         COMMAND ${CMAKE_COMMAND} -DDIR=${CMAKE_CURRENT_SOURCE_DIR}/good_core -DCORE=good_core
                 -P ${ROADRIG_PURITY_SCRIPT})
