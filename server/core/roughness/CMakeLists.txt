# Sources of server/core/roughness (added to clawplan_core).
