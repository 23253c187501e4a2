# clawplan_core: the paper's geometry (scan I/O, wall frame, resampling,
# discriminators, roughness, synthetic walls). One library; every concept
# folder below adds its own sources.
add_library(clawplan_core STATIC
  status.cc
  point_patch.cc
  number_text.cc
  units.cc
)
target_include_directories(clawplan_core PUBLIC ${PROJECT_SOURCE_DIR}/server)
target_link_libraries(clawplan_core PUBLIC Eigen3::Eigen Threads::Threads)
target_compile_options(clawplan_core PRIVATE -O3)

add_subdirectory(geometry)
add_subdirectory(discriminator)
add_subdirectory(io)
add_subdirectory(frame)
add_subdirectory(resample)
add_subdirectory(profile)
add_subdirectory(roughness)
add_subdirectory(synth)
add_subdirectory(pipeline)
add_subdirectory(claw)
add_subdirectory(tiling)
