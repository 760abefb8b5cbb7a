# The installed layout and the exported CMake package.
#
#   PREFIX/bin/roadrig                          the one binary
#   PREFIX/share/roadrig/qos/*.xml              the QoS files (deploy/qos)
#   PREFIX/share/roadrig/scenarios/...          scenarios, vehicles, sweeps
#   PREFIX/share/roadrig/paper_claims.yaml      the paper report's claims
#   PREFIX/include/roadrig/idl/...              the topic types (generated headers, the IDL)
#   PREFIX/include/roadrig/plant/core/...       the plant core's headers
#   PREFIX/lib/libroadrig_*.a                   roadrig::types, roadrig::plant_core
#   PREFIX/lib/cmake/roadrig/                   roadrigConfig.cmake: find_package(roadrig)
#   PREFIX/share/doc/roadrig/                   README.md and docs/
#   PREFIX/lib/systemd/system/roadrig-*@.service systemd template units (deploy/systemd)
#
# The binary finds its data at BIN/../share/roadrig (cli/data_files.h); the build tree gets the
# same layout here, as links into the source tree, so that build/bin/roadrig finds it the same
# way.
include(CMakePackageConfigHelpers)

set(ROADRIG_BUILD_DATA ${CMAKE_BINARY_DIR}/share/roadrig)
file(MAKE_DIRECTORY ${ROADRIG_BUILD_DATA})
foreach(link qos:deploy/qos scenarios:scenarios paper_claims.yaml:report/paper_claims.yaml)
  string(REPLACE ":" ";" pair ${link})
  list(GET pair 0 name)
  list(GET pair 1 target)
  file(CREATE_LINK ${CMAKE_SOURCE_DIR}/${target} ${ROADRIG_BUILD_DATA}/${name} SYMBOLIC)
endforeach()

install(TARGETS roadrig RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY ${CMAKE_SOURCE_DIR}/deploy/qos/ DESTINATION ${CMAKE_INSTALL_DATADIR}/roadrig/qos
        FILES_MATCHING PATTERN "*.xml")
install(DIRECTORY ${CMAKE_SOURCE_DIR}/scenarios/ DESTINATION ${CMAKE_INSTALL_DATADIR}/roadrig/scenarios)
install(FILES ${CMAKE_SOURCE_DIR}/report/paper_claims.yaml
        DESTINATION ${CMAKE_INSTALL_DATADIR}/roadrig)
install(FILES ${CMAKE_SOURCE_DIR}/README.md DESTINATION ${CMAKE_INSTALL_DOCDIR})
if(EXISTS ${CMAKE_SOURCE_DIR}/docs)
  install(DIRECTORY ${CMAKE_SOURCE_DIR}/docs/ DESTINATION ${CMAKE_INSTALL_DOCDIR})
endif()

install(TARGETS roadrig_idl_types roadrig_types roadrig_plant_core EXPORT roadrigTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(EXPORT roadrigTargets NAMESPACE roadrig:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/roadrig)
configure_package_config_file(${CMAKE_SOURCE_DIR}/cmake/roadrigConfig.cmake.in
  ${CMAKE_BINARY_DIR}/roadrigConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/roadrig
  PATH_VARS CMAKE_INSTALL_INCLUDEDIR CMAKE_INSTALL_DATADIR)
write_basic_package_version_file(${CMAKE_BINARY_DIR}/roadrigConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_BINARY_DIR}/roadrigConfig.cmake ${CMAKE_BINARY_DIR}/roadrigConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/roadrig)

# systemd template units for lab machines (deploy/systemd): roadrig-ROLE@RUN.service reads
# /etc/roadrig/RUN.env; an example of that file under share/roadrig/systemd.
# Written at install time (cmake/InstallUnits.cmake), so that their paths are those of the
# prefix installed to (/usr in the Debian package, whatever the build's prefix).
install(CODE "set(ROADRIG_UNIT_SOURCE \"${CMAKE_SOURCE_DIR}/deploy/systemd\")
set(ROADRIG_BINDIR \"${CMAKE_INSTALL_BINDIR}\")
set(ROADRIG_DATADIR \"${CMAKE_INSTALL_DATADIR}\")
set(ROADRIG_DOCDIR \"${CMAKE_INSTALL_DOCDIR}\")")
install(SCRIPT ${CMAKE_SOURCE_DIR}/cmake/InstallUnits.cmake)
install(FILES ${CMAKE_SOURCE_DIR}/deploy/systemd/run.env
        DESTINATION ${CMAKE_INSTALL_DATADIR}/roadrig/systemd)

# A Debian package of the install (cpack -G DEB in the build folder): roadrig_VERSION_ARCH.deb,
# installed under /usr, its library dependencies found by dpkg-shlibdeps (Fast DDS, spdlog,
# yaml-cpp, ...), gnuplot recommended for the figures.
set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME roadrig)
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "${PROJECT_DESCRIPTION}")
set(CPACK_PACKAGE_CONTACT "roadrig developers <roadrig@localhost>")
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_SET_DESTDIR ON)  # the install runs with prefix /usr into a staging DESTDIR
set(CPACK_INSTALL_PREFIX /usr)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
# openssl: roadrig security init makes a lab's folder with the openssl command.
set(CPACK_DEBIAN_PACKAGE_DEPENDS "openssl")
set(CPACK_DEBIAN_PACKAGE_RECOMMENDS "gnuplot-nox, fonts-dejavu-core")
include(CPack)
