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

clawplan_add_test(drop_non_finite_client_test drop_non_finite_client_test.cc)
target_link_libraries(drop_non_finite_client_test PRIVATE clawplan_client clawplan_api
                      clawplan_test_support clawplan_test_wall_requests)
target_compile_definitions(drop_non_finite_client_test PRIVATE
  GRASP_SERVER="$<TARGET_FILE:grasp_server>")
add_dependencies(drop_non_finite_client_test grasp_server)

# The header-only PCL adapter, built and tested only when PCL is found (it
# is the only file including pcl_cloud.h; PCL's headers compile slowly).
find_package(PCL 1.13 QUIET COMPONENTS common)
if(PCL_FOUND)
  clawplan_add_test(pcl_cloud_test pcl_cloud_test.cc)
  # The imported pcl_common target brings PCL's include directories as
  # system includes (see tests/core/io/CMakeLists.txt).
  target_link_libraries(pcl_cloud_test PRIVATE clawplan_client clawplan_api pcl_common
                        clawplan_test_support clawplan_test_wall_requests)
  set_source_files_properties(pcl_cloud_test.cc PROPERTIES COMPILE_OPTIONS "${PCL_DEFINITIONS}")
  target_compile_definitions(pcl_cloud_test PRIVATE GRASP_SERVER="$<TARGET_FILE:grasp_server>")
  add_dependencies(pcl_cloud_test grasp_server)
else()
  message(STATUS "PCL not found: pcl_cloud_test (the PCL adapter's test) is not built")
endif()
