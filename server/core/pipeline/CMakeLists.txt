target_sources(clawplan_core PRIVATE analysis.cc)
