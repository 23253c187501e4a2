# Tests of profile. literal_discriminator_2d.cc is the O(N^2) literal
# reading of the spec's 2D discriminator, the oracle of the fast path.
clawplan_add_test(profile_test
  literal_discriminator_2d.cc
  discriminator_2d_test.cc
  datum_interpolation_test.cc
  profile_extraction_test.cc
  curve_typing_test.cc
)
