# Claw model, hook sweep, holding force and pose planner (issue 4).
target_sources(clawplan_core PRIVATE
  claw_model.cc
  holding_force.cc
  hook_sweep.cc
  pose_planner.cc
)
