target_sources(clawplan_core PRIVATE orient2d.cc)
