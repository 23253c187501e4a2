# install() and export(): an outside CMake project can
#   find_package(clawplan CONFIG REQUIRED)
#   target_link_libraries(app PRIVATE clawplan::core clawplan::client)
# against an installed tree (cmake --install <build> --prefix <dir>).
# Installed headers are the public ones only: core/include/clawplan/,
# client/include/clawplan/client/ and the generated grasp/v1/*.pb.h (with
# the google/rpc/*.pb.h they include) that the client library's headers
# include. tests/install checks all of it.
include(CMakePackageConfigHelpers)

get_property(clawplan_exported GLOBAL PROPERTY CLAWPLAN_EXPORTED_TARGETS)
install(TARGETS ${clawplan_exported} EXPORT clawplanTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(TARGETS grasp_server grasp_client claw_adapter sim_claw
        RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/core/include/ ${PROJECT_SOURCE_DIR}/client/include/
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} FILES_MATCHING PATTERN "*.h")
install(DIRECTORY ${PROJECT_BINARY_DIR}/proto/grasp ${PROJECT_BINARY_DIR}/proto/google
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} FILES_MATCHING PATTERN "*.pb.h")
install(FILES ${PROJECT_SOURCE_DIR}/proto/grasp/v1/grasp.proto
        DESTINATION ${CMAKE_INSTALL_DATADIR}/clawplan/proto/grasp/v1)
install(FILES ${PROJECT_SOURCE_DIR}/proto/google/rpc/status.proto
              ${PROJECT_SOURCE_DIR}/proto/google/rpc/error_details.proto
        DESTINATION ${CMAKE_INSTALL_DATADIR}/clawplan/proto/google/rpc)

set(clawplan_cmake_dir ${CMAKE_INSTALL_LIBDIR}/cmake/clawplan)
install(EXPORT clawplanTargets NAMESPACE clawplan:: DESTINATION ${clawplan_cmake_dir})
export(EXPORT clawplanTargets NAMESPACE clawplan::
       FILE ${PROJECT_BINARY_DIR}/clawplanTargets.cmake)
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/clawplanConfig.cmake.in
  ${PROJECT_BINARY_DIR}/clawplanConfig.cmake INSTALL_DESTINATION ${clawplan_cmake_dir})
write_basic_package_version_file(${PROJECT_BINARY_DIR}/clawplanConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/clawplanConfig.cmake
              ${PROJECT_BINARY_DIR}/clawplanConfigVersion.cmake
        DESTINATION ${clawplan_cmake_dir})

# For the layering test: each core concept and the concepts it declares.
get_property(clawplan_layers GLOBAL PROPERTY CLAWPLAN_CORE_LAYERS)
string(REPLACE ";" "\n" clawplan_layers_text "${clawplan_layers}")
file(WRITE ${PROJECT_BINARY_DIR}/core_layers.txt "${clawplan_layers_text}\n")
