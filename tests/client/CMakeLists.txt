# The client library (client/) against a real grasp_server on loopback
# (tests/support/server_process.h).
clawplan_add_test(client_retry_policy_test retry_policy_test.cc)
target_link_libraries(client_retry_policy_test PRIVATE clawplan_client)

clawplan_add_test(planner_client_test planner_client_test.cc unused_loopback_address.cc)
target_link_libraries(planner_client_test PRIVATE clawplan_client clawplan_test_support
                      clawplan_test_wall_requests)
target_compile_definitions(planner_client_test PRIVATE
  GRASP_SERVER="$<TARGET_FILE:grasp_server>")
add_dependencies(planner_client_test grasp_server)

clawplan_add_test(plan_grasp_client_test plan_grasp_client_test.cc unused_loopback_address.cc)
target_link_libraries(plan_grasp_client_test PRIVATE clawplan_client clawplan_api clawplan_test_support)
target_compile_definitions(plan_grasp_client_test PRIVATE
  GRASP_SERVER="$<TARGET_FILE:grasp_server>")
add_dependencies(plan_grasp_client_test grasp_server)

clawplan_add_test(fan_out_test fan_out_test.cc)
target_link_libraries(fan_out_test PRIVATE clawplan_client clawplan_test_support
                      clawplan_test_wall_requests)
target_compile_definitions(fan_out_test PRIVATE GRASP_SERVER="$<TARGET_FILE:grasp_server>")
add_dependencies(fan_out_test grasp_server)
