# Sources of server/core/resample (added to clawplan_core).
