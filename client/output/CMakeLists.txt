# clawplan_output: writers of analysis results for people and viewers
# (top-view SVG, coloured PLY). Headers are included as "output/...".
add_library(clawplan_output STATIC
  graspability_ply.cc
  graspability_svg.cc
)
target_include_directories(clawplan_output PUBLIC ${PROJECT_SOURCE_DIR}/client)
target_link_libraries(clawplan_output PUBLIC clawplan_core)
