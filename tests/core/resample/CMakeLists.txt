# The real rock scan is the demo's bundled copy (deploy/sample, with its
# licence), passed in as CLAWPLAN_SAMPLE_DIR by clawplan_add_test.
clawplan_add_test(resample_test
  bicubic_test.cc
  crop_test.cc
  neighbour_grid_test.cc
  scattered_interpolation_test.cc
  grid_resampler_test.cc
  grid_shape_test.cc
  rock_scan_test.cc
)
