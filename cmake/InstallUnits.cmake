# Install-time script (cmake/RoadrigPackage.cmake): the systemd template units of
# deploy/systemd with the paths of the prefix installed to, under DESTDIR when one is set.
set(CMAKE_INSTALL_FULL_BINDIR "${CMAKE_INSTALL_PREFIX}/${ROADRIG_BINDIR}")
set(CMAKE_INSTALL_FULL_DATADIR "${CMAKE_INSTALL_PREFIX}/${ROADRIG_DATADIR}")
set(CMAKE_INSTALL_FULL_DOCDIR "${CMAKE_INSTALL_PREFIX}/${ROADRIG_DOCDIR}")
foreach(role plant road driver monitor)
  set(unit "$ENV{DESTDIR}${CMAKE_INSTALL_PREFIX}/lib/systemd/system/roadrig-${role}@.service")
  message(STATUS "Installing: ${unit}")
  configure_file("${ROADRIG_UNIT_SOURCE}/roadrig-${role}@.service.in" "${unit}" @ONLY)
endforeach()
