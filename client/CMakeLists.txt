# Client side: the C++ client library of grasp_server (lib/), the result
# writers for people (output/: SVG, PLY) and the grasp_client CLI (cli/).
add_subdirectory(lib)
add_subdirectory(output)

add_library(clawplan_cli STATIC
  cli/analysis_flags.cc
  cli/analyze_command.cc
  cli/analyze_outputs.cc
  cli/exit_codes.cc
  cli/flag_parser.cc
  cli/flag_values.cc
  cli/plan_command.cc
  cli/profile_command.cc
  cli/remote_analyze.cc
  cli/remote_bench.cc
  cli/remote_common.cc
  cli/remote_info.cc
  cli/remote_stream.cc
  cli/response_json.cc
  cli/synth_command.cc
  cli/text_output.cc
)
target_include_directories(clawplan_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(clawplan_cli PUBLIC clawplan_core clawplan_api clawplan_client
                      clawplan_output clawplan_claw_json
                      nlohmann_json::nlohmann_json)

add_executable(grasp_client cli/grasp_client_main.cc)
target_link_libraries(grasp_client PRIVATE clawplan_cli)
add_subdirectory(claw_control)
add_subdirectory(claw)
add_subdirectory(adapter)
