# The geometry core: the paper's geometry as one library per concept, with
# no gRPC, protobuf or spdlog anywhere (tests/core/layering_test.py checks
# it). Public headers: include/clawplan/. Linked by the server, the client
# library, the command-line tools and the tests alike.
#
#   base           Status/Result, units, number text
#   compute        the process's compute-thread budget (ComputePool) and the usable
#                  cores (affinity, cgroup quota)
#   patch          PointPatch and PointsView (-> base)
#   geometry       exact orientation predicate
#   resample       cropping, regular grids and resampling onto them (-> patch)
#   io             PCD, PLY, XYZ/CSV readers and the XYZ writer (-> resample for
#                  the grid shape of XYZ and PLY files, patch)
#   frame          wall-frame estimation (-> patch)
#   discriminator  the 3D discriminator (-> compute, geometry, patch)
#   profile        2D profiles and the 2D discriminator (-> patch)
#   roughness      least squares references, Gaussian filter, height parameters (-> patch)
#   synth          seeded synthetic walls, two-scale walls (-> resample, roughness)
#   pipeline       crop -> frame -> resample -> discriminator -> roughness; fine patches
#                  placed for the planner (-> claw)
#   tiling         exact tiling of the discriminator (-> discriminator)
#   multiscale     claw-scale slope field, catch model from fine patches, row catch
#                  probability (-> discriminator)
#   claw           claw model, hook sweep, holding force, pose planner (-> multiscale,
#                  discriminator)
#   claw_json      claw model files (-> claw, nlohmann_json)
clawplan_core_library(base SOURCES base/status.cc base/units.cc base/number_text.cc)
clawplan_core_library(patch SOURCES patch/point_patch.cc patch/finite_points.cc DEPENDS base EXTERNAL Eigen3::Eigen)
clawplan_core_library(geometry SOURCES geometry/orient2d.cc)
clawplan_core_library(compute SOURCES compute/compute_pool.cc compute/usable_cores.cc
  EXTERNAL Threads::Threads)
clawplan_core_library(resample
  SOURCES resample/bicubic.cc resample/crop.cc resample/grid_resampler.cc resample/grid_shape.cc
          resample/neighbour_grid.cc resample/regular_grid.cc resample/scattered_interpolation.cc
  DEPENDS patch base)
clawplan_core_library(io
  SOURCES io/lzf.cc io/patch_builder.cc io/pcd_reader.cc io/ply_reader.cc io/scan_reader.cc
          io/xyz_reader.cc
  DEPENDS resample patch base)
clawplan_core_library(frame SOURCES frame/wall_frame.cc DEPENDS patch base)
clawplan_core_library(discriminator
  SOURCES discriminator/contact_finder.cc discriminator/discriminator_3d.cc
          discriminator/discriminator_options.cc discriminator/grasp_evaluation.cc
          discriminator/occupancy_grid.cc discriminator/point_validation.cc discriminator/radius_grid.cc
  DEPENDS compute geometry patch base EXTERNAL Threads::Threads)
clawplan_core_library(profile
  SOURCES profile/profile.cc profile/datum_interpolation.cc profile/discriminator_2d.cc
          profile/profile_extraction.cc profile/curve_typing.cc
  DEPENDS patch base)
clawplan_core_library(roughness
  SOURCES roughness/least_squares_plane.cc roughness/gaussian_filter.cc roughness/roughness.cc
  DEPENDS patch base)
clawplan_core_library(synth SOURCES synth/synthetic_wall.cc synth/two_scale_wall.cc
  DEPENDS resample roughness patch base)
clawplan_core_library(pipeline SOURCES pipeline/analysis.cc pipeline/fine_patches.cc
  DEPENDS claw discriminator frame resample roughness patch base)
clawplan_core_library(tiling SOURCES tiling/tile_layout.cc tiling/tiled_discriminator.cc
  DEPENDS discriminator patch base EXTERNAL Threads::Threads)
clawplan_core_library(multiscale
  SOURCES multiscale/band_coverage.cc multiscale/catch_model.cc multiscale/row_catch.cc
          multiscale/slope_field.cc
  DEPENDS discriminator patch base EXTERNAL Threads::Threads)
clawplan_core_library(claw
  SOURCES claw/claw_model.cc claw/holding_force.cc claw/hook_sweep.cc claw/multiscale_hooks.cc
          claw/pose_coverage.cc claw/pose_evaluation.cc claw/pose_planner.cc claw/pose_ranking.cc
          claw/steep_contacts.cc
  DEPENDS multiscale discriminator patch base EXTERNAL Threads::Threads)
# Claw model files (JSON): its own library so that the rest of the core does
# not depend on a JSON library.
clawplan_core_library(claw_json SOURCES claw/claw_model_json.cc
  DEPENDS claw base EXTERNAL nlohmann_json::nlohmann_json)

# Bitwise reproducible synthetic walls across compilers: no fused
# multiply-add contraction in them or in the plane fit, grid detection and
# bicubic interpolation they use (GCC in ISO mode already defaults to off;
# Clang does not).
set_source_files_properties(roughness/least_squares_plane.cc synth/synthetic_wall.cc
  synth/two_scale_wall.cc resample/regular_grid.cc resample/bicubic.cc
  PROPERTIES COMPILE_OPTIONS "$<$<CXX_COMPILER_ID:GNU,Clang,AppleClang>:-ffp-contract=off>")

# clawplan::core: the whole core (every concept above but claw_json).
add_library(clawplan_core INTERFACE)
target_link_libraries(clawplan_core INTERFACE
  clawplan_base clawplan_compute clawplan_patch clawplan_geometry clawplan_io clawplan_frame
  clawplan_resample clawplan_discriminator clawplan_profile clawplan_roughness clawplan_synth clawplan_pipeline
  clawplan_tiling clawplan_multiscale clawplan_claw)
clawplan_exported_library(clawplan_core core)

# The core's internal headers (core/<concept>/*.h), for the tests only.
add_library(clawplan_core_internal INTERFACE)
target_include_directories(clawplan_core_internal INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(clawplan_core_internal INTERFACE clawplan_core)
