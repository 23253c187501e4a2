# Sources of server/core/profile (added to clawplan_core): 2D profiles,
# the paper's Section 3.1 discriminator, datum-length interpolation,
# profile extraction from a 3D patch, curve typing.
target_sources(clawplan_core PRIVATE
  profile.cc
  datum_interpolation.cc
  discriminator_2d.cc
  profile_extraction.cc
  curve_typing.cc
)
