# grasp_client (cli/): the binary in-process commands, its remote commands
# against a real grasp_server on loopback, and the output writers.
clawplan_add_test(grasp_client_test grasp_client_test.cc)
target_link_libraries(grasp_client_test PRIVATE clawplan_test_support nlohmann_json::nlohmann_json)
target_compile_definitions(grasp_client_test PRIVATE GRASP_CLIENT="$<TARGET_FILE:grasp_client>")
add_dependencies(grasp_client_test grasp_client)

clawplan_add_test(remote_cli_test remote_cli_test.cc ../client/unused_loopback_address.cc)
target_link_libraries(remote_cli_test PRIVATE clawplan_cli clawplan_test_support
                      clawplan_test_wall_requests nlohmann_json::nlohmann_json)
target_compile_definitions(remote_cli_test PRIVATE
  GRASP_SERVER="$<TARGET_FILE:grasp_server>"
  GRASP_CLIENT="$<TARGET_FILE:grasp_client>")
add_dependencies(remote_cli_test grasp_server grasp_client)

clawplan_add_test(output_test
  output/graspability_svg_test.cc
  output/graspability_ply_test.cc
)
target_link_libraries(output_test PRIVATE clawplan_output clawplan_test_support)
