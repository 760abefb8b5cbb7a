# Example processes of other authors, built with the tests and run by them (tests/distributed):
# a driver on Eclipse Cyclone DDS (Debian's cyclonedds-dev), its types made from idl/roadrig.idl
# by Cyclone's idlc. examples/fastdds_driver is a project of its own, built by its test against
# the installed package (find_package(roadrig)); examples/ci is docs/ci.md's job.
find_package(CycloneDDS CONFIG QUIET)
if(CycloneDDS_FOUND)
  enable_language(C)
  idlc_generate(TARGET roadrig_example_cyclone_types FILES ${ROADRIG_SOURCE_ROOT}/idl/roadrig.idl)
  add_executable(cyclone_driver cyclone_driver/cyclone_driver.c)
  target_link_libraries(cyclone_driver PRIVATE roadrig_example_cyclone_types CycloneDDS::ddsc)
else()
  message(STATUS "Cyclone DDS not found: the example examples/cyclone_driver is not built "
                 "(deploy/setup --test installs cyclonedds-dev)")
endif()
