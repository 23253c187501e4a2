# Sources of server/core/roughness (added to clawplan_core): least-squares
# references (line, height plane, orthogonal plane), the ISO 16610-21
# Gaussian filter and the ISO 4287 / 25178 height parameters.
target_sources(clawplan_core PRIVATE
  least_squares_plane.cc
  gaussian_filter.cc
  roughness.cc
)
# FitHeightPlane feeds the synthetic walls, which promise bitwise identical
# output across compilers: no fused multiply-add contraction here.
set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/least_squares_plane.cc
  TARGET_DIRECTORY clawplan_core
  PROPERTIES COMPILE_OPTIONS "$<$<CXX_COMPILER_ID:GNU,Clang,AppleClang>:-ffp-contract=off>")
