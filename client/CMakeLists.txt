# clawplan::client: the C++ client library of grasp_server (PlannerClient,
# AnalyzeStream, FanOutAnalysis). Public headers: include/clawplan/client/.
add_library(clawplan_client STATIC
  analyze_stream.cc
  fan_out_analysis.cc
  planner_client.cc
  retry_policy.cc
)
target_include_directories(clawplan_client PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(clawplan_client PUBLIC clawplan_core clawplan_proto Threads::Threads
                      PRIVATE clawplan_api)
clawplan_exported_library(clawplan_client client)
