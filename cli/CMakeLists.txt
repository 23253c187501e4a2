# grasp_client, the reference command-line tool: one command a file
# (analyze, plan, profile, synth, and the remote ones), the result writers
# for people (output/: SVG, PLY). Headers: "cli/NAME.h", "cli/output/NAME.h".
add_library(clawplan_output STATIC
  output/graspability_ply.cc
  output/graspability_svg.cc
  output/svg_fine_patches.cc
  output/svg_plot.cc
  output/svg_poses.cc
  output/svg_text.cc
)
target_include_directories(clawplan_output PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(clawplan_output PUBLIC clawplan_core)

# The JSON of one planned claw pose (pose_json.h): its own library, the core
# and nlohmann_json only, so that other tools can write the same document.
add_library(clawplan_pose_json STATIC pose_json.cc)
target_include_directories(clawplan_pose_json PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(clawplan_pose_json PUBLIC clawplan_core nlohmann_json::nlohmann_json)

add_library(clawplan_cli STATIC
  analysis_flags.cc
  analyze_command.cc
  analyze_outputs.cc
  command_line.cc
  plan_command.cc
  profile_command.cc
  remote_analyze.cc
  remote_bench.cc
  remote_common.cc
  remote_info.cc
  remote_stream.cc
  response_json.cc
  synth_command.cc
  text_output.cc
)
target_include_directories(clawplan_cli PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(clawplan_cli PUBLIC clawplan_core clawplan_api clawplan_client
                      clawplan_output clawplan_claw_json clawplan_flags clawplan_pose_json
                      nlohmann_json::nlohmann_json)

add_executable(grasp_client grasp_client_main.cc)
target_link_libraries(grasp_client PRIVATE clawplan_cli)
