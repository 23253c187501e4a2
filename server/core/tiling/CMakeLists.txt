target_sources(clawplan_core PRIVATE
  tile_layout.cc
  tiled_discriminator.cc
)
