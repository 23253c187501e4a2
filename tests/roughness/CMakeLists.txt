# Tests of roughness (least-squares references, Gaussian filter, height
# parameters, pre-screen) and of the synthetic walls.
clawplan_add_test(roughness_test
  least_squares_plane_test.cc
  gaussian_filter_test.cc
  roughness_test.cc
)
clawplan_add_test(synthetic_wall_test
  synthetic_wall_test.cc
)
