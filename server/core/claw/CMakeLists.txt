# Claw model, hook sweep, holding force and pose planner (issue 4).
target_sources(clawplan_core PRIVATE
  claw_model.cc
  holding_force.cc
  hook_sweep.cc
  pose_planner.cc
)

# Claw model files (JSON): kept out of clawplan_core so that the core does
# not depend on a JSON library.
add_library(clawplan_claw_json STATIC claw_model_json.cc)
target_link_libraries(clawplan_claw_json PUBLIC clawplan_core nlohmann_json::nlohmann_json)
