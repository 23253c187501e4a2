target_sources(clawplan_core PRIVATE
  contact_finder.cc
  discriminator_3d.cc
  discriminator_options.cc
  grasp_evaluation.cc
  radius_grid.cc
)
