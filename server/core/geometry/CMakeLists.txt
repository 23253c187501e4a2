# Sources of server/core/geometry (added to clawplan_core).
