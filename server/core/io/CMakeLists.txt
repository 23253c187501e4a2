# Sources of server/core/io (added to clawplan_core).
