# Tests of patch: dropping non-finite points (finite_points.h) and the
# pipeline's drop_non_finite option, against the brute-force oracle.
clawplan_add_test(finite_points_test finite_points_test.cc)
