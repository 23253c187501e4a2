# Tests of io: the scan readers (PCD, PLY, XYZ), the LZF decompressor and
# the XYZ writer. pcl_roundtrip_test.cc cross-checks the PCD reader against
# files PCL itself writes; it is the only file that includes PCL headers.
set(io_test_sources
  lzf_test.cc
  pcd_reader_test.cc
  ply_reader_test.cc
  xyz_reader_test.cc
  scan_reader_test.cc
)
if(CLAWPLAN_TESTS_USE_PCL)
  find_package(PCL 1.13 REQUIRED COMPONENTS common io)
  list(APPEND io_test_sources pcl_roundtrip_test.cc)
endif()

clawplan_add_test(io_test ${io_test_sources})
target_link_libraries(io_test PRIVATE clawplan_test_support)

if(CLAWPLAN_TESTS_USE_PCL)
  # The imported pcl_* targets bring their include directories as system
  # includes (PCL_INCLUDE_DIRS lists /usr/include, which breaks
  # #include_next when passed as -I).
  target_link_libraries(io_test PRIVATE pcl_common pcl_io)
  set_source_files_properties(pcl_roundtrip_test.cc PROPERTIES
    COMPILE_OPTIONS "${PCL_DEFINITIONS}")
endif()
