# Sources of server/core/synth (added to clawplan_core).
