# find_package(clawplan) from an outside project against the installed tree
# (cmake/ClawplanInstall.cmake): install, check the headers, build and run
# tests/install/consumer with this build's compiler and flags (a sanitizer
# build's static libraries need the same -fsanitize flags).
add_test(NAME install_consumer
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/install_test.sh ${PROJECT_BINARY_DIR}
                 ${CMAKE_CURRENT_BINARY_DIR}/work ${CMAKE_CXX_COMPILER} "${CMAKE_CXX_FLAGS}")
set_tests_properties(install_consumer PROPERTIES TIMEOUT 600 RUN_SERIAL TRUE)
