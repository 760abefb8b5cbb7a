# The installed package: find_package(roadrig) from another project, and the installed binary
# moved away from the tree it was built from.
add_test(NAME package.installed_and_moved
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/package_test.sh ${CMAKE_BINARY_DIR} ${ROADRIG_SOURCE_ROOT}
                 ${CMAKE_CURRENT_BINARY_DIR}/work 229)
set_tests_properties(package.installed_and_moved PROPERTIES TIMEOUT 300)
# The Debian package (CPack): built, its files, dependencies and units checked, its binary run
# from the extracted tree; installed with apt-get into a debootstrap root only with
# ROADRIG_CLEAN_ROOT=1 (minutes, a Debian mirror), else skipped.
add_test(NAME package.deb
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/deb_test.sh ${CMAKE_BINARY_DIR} ${CMAKE_CURRENT_BINARY_DIR}/deb extract)
add_test(NAME package.deb_clean_root
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/deb_test.sh ${CMAKE_BINARY_DIR} ${CMAKE_CURRENT_BINARY_DIR}/deb_clean clean)
set_tests_properties(package.deb PROPERTIES TIMEOUT 300)
set_tests_properties(package.deb_clean_root PROPERTIES TIMEOUT 1800 SKIP_RETURN_CODE 77)
