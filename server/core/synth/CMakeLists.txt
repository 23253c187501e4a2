# Sources of server/core/synth (added to clawplan_core): seeded synthetic
# walls for tests, benchmarks and the demo.
target_sources(clawplan_core PRIVATE
  synthetic_wall.cc
)
# Bitwise reproducible output across compilers/targets: no fused
# multiply-add contraction (GCC in ISO mode already defaults to off; Clang
# does not).
set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/synthetic_wall.cc
  TARGET_DIRECTORY clawplan_core
  PROPERTIES COMPILE_OPTIONS "$<$<CXX_COMPILER_ID:GNU,Clang,AppleClang>:-ffp-contract=off>")
