clawplan_add_test(roughness_test
  least_squares_plane_test.cc
  gaussian_filter_test.cc
  roughness_test.cc
)
