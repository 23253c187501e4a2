# clawplan_client: the C++ client library of grasp_server (PlannerClient,
# AnalyzeStream). Headers are included as "lib/...".
add_library(clawplan_client STATIC
  analyze_stream.cc
  fan_out_analysis.cc
  planner_client.cc
  retry_policy.cc
)
target_include_directories(clawplan_client PUBLIC ${PROJECT_SOURCE_DIR}/client)
target_link_libraries(clawplan_client PUBLIC clawplan_api clawplan_proto Threads::Threads)
