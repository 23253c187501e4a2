# Sources of server/core/resample (added to clawplan_core).
target_sources(clawplan_core PRIVATE
  bicubic.cc
  crop.cc
  grid_resampler.cc
  neighbour_grid.cc
  regular_grid.cc
  scattered_interpolation.cc
)
