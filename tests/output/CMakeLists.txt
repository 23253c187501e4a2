# Tests of client/output: the graspability SVG and PLY writers.
clawplan_add_test(output_test
  graspability_svg_test.cc
  graspability_ply_test.cc
)
target_link_libraries(output_test PRIVATE clawplan_output clawplan_test_support)
