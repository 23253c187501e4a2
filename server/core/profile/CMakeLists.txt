# Sources of server/core/profile (added to clawplan_core).
