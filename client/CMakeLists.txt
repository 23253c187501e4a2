# Client tools: the grasp_client CLI (and, later, the client library).
add_library(clawplan_cli STATIC
  cli/analysis_flags.cc
  cli/analyze_command.cc
  cli/exit_codes.cc
  cli/flag_parser.cc
  cli/flag_values.cc
  cli/json_report.cc
  cli/profile_command.cc
  cli/synth_command.cc
  cli/text_output.cc
)
target_include_directories(clawplan_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(clawplan_cli PUBLIC clawplan_core clawplan_output nlohmann_json::nlohmann_json)

add_executable(grasp_client cli/grasp_client_main.cc)
target_link_libraries(grasp_client PRIVATE clawplan_cli)
add_subdirectory(output)
