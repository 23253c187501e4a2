# Sources of server/core/io (added to clawplan_core): scan readers and the
# XYZ writer. See scan_reader.h for the entry points.
target_sources(clawplan_core PRIVATE
  lzf.cc
  patch_builder.cc
  pcd_reader.cc
  ply_reader.cc
  scan_reader.cc
  xyz_reader.cc
)
