# The installed package: find_package(roadrig) from another project, and the installed binary
# moved away from the tree it was built from.
add_test(NAME package.installed_and_moved
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/package_test.sh ${CMAKE_BINARY_DIR} ${ROADRIG_SOURCE_ROOT}
                 ${CMAKE_CURRENT_BINARY_DIR}/work 229)
set_tests_properties(package.installed_and_moved PROPERTIES TIMEOUT 300)
