# Sources of server/core/discriminator (added to clawplan_core).
