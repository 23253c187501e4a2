# Sources of server/core/frame (added to clawplan_core).
