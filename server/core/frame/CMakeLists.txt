# Sources of server/core/frame (added to clawplan_core).
target_sources(clawplan_core PRIVATE
  wall_frame.cc
)
