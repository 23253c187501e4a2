// Parameters of the 3D graspability discriminator (spec: "Parameters").
//
// Ceres-style: one Options struct with the paper's defaults, validated once
// by ValidateDiscriminatorOptions before any work starts.
#pragma once

#include <cstddef>
#include <functional>
#include <optional>
#include <vector>

#include <Eigen/Core>

#include "clawplan/status.h"

namespace clawplan {

class ComputePool;  // clawplan/compute/compute_pool.h

// An axis-aligned rectangle in the wall plane (metres, the coordinates of
// the points as given to the discriminator).
struct FootprintRect {
  double x_min = 0, x_max = 0, y_min = 0, y_max = 0;
};

struct DiscriminatorOptions {
  // Hook-tip radius r (metres), > 0. Paper: 10 µm and 20 µm.
  double hook_radius_m = 10e-6;

  // Minimum graspable angle theta_min (radians), in [0, pi/2). Paper: 40°.
  double theta_min_rad = 0.6981317007977318;  // 40 degrees

  // Drag directions d of the hook tip, one result per entry. Need not be
  // unit length (they are normalised) but must be finite and non-zero.
  // Default: down the wall, (0, -1, 0).
  std::vector<Eigen::Vector3d> drag_directions = {Eigen::Vector3d(0, -1, 0)};

  // Relative tolerance tau of every threshold (spec: "Tolerances").
  double tolerance = 1e-9;

  // Footprint of the boundary rule (spec step 5). When empty, the x-y
  // bounding box of the points; otherwise this rectangle (a region of
  // interest), applied the same way: a contact whose centre is closer than
  // r*(1 - tau) to an edge of the rectangle, or outside it, is a boundary
  // contact.
  std::optional<FootprintRect> footprint;

  // Occupancy footprint (spec step 5, OccupancyGrid in occupancy_grid.h):
  // cell side c in metres, > 0, or 0 (default) for none. With it a contact
  // is also a boundary contact when an empty cell of the cloud's occupancy
  // grid comes closer than r*(1 - tau) to its centre, so no contact is
  // placed over a hole or a ragged edge of the scan. The grid is always the
  // whole cloud's, anchored at its bounding box, whatever `footprint` says.
  double occupancy_cell_m = 0;

  // Count boundary contacts as ordinary contacts (spec step 5, "unless the
  // caller asks to include them"). Default: excluded, counted apart.
  bool include_boundary = false;

  // Worker threads; 0 means the usable cores (clawplan/compute/usable_cores.h).
  int num_threads = 0;
  // Not owned; when set, the threads beyond the caller's are borrowed from
  // this pool's budget (compute_pool.h) instead of started per call, so
  // num_threads is the most the call may use, not what it gets.
  ComputePool* compute_pool = nullptr;

  // Polled between work chunks (about every thousand points). Returning
  // true stops the computation, which then returns CANCELLED. May be called
  // from any worker thread, concurrently.
  std::function<bool()> should_stop;

  // Called with the completed fraction in [0, 1] (monotonic, from any one
  // thread at a time) between work chunks.
  std::function<void(double fraction)> on_progress;
};

// OK, or INVALID_ARGUMENT naming the offending field: hook_radius_m not
// finite or <= 0, theta_min_rad outside [0, pi/2) or NaN, a drag direction
// zero or non-finite, tolerance outside [0, 1e-3], a footprint with
// non-finite or inverted bounds, occupancy_cell_m negative or not finite,
// num_threads < 0.
Status ValidateDiscriminatorOptions(const DiscriminatorOptions& options);

// The paper's friction link (Eq. 1), offered as a way to choose theta_min.
// Let phi = pi/2 - theta be the elevation of the contact normal above the
// wall plane, against the drag direction (what the grasp test compares with
// theta_min), and alpha the angle between the hook's pulling force and the
// wall normal (pi/2: pulling along the wall, the claw's cylinder axis). The
// contact is self-locking when the force lies inside the friction cone of
// half-angle atan(mu) around the inward contact normal, which is
// alpha < phi + atan(mu). Hence theta_min = max(0, alpha - atan(mu)).
// Example: alpha = 90°, mu = 0.84 gives theta_min ≈ 50°. mu = 0 with alpha = pi/2 leaves no
// graspable contact at all and is OUT_OF_RANGE.
// INVALID_ARGUMENT for mu < 0 or non-finite, alpha outside [0, pi/2].
Result<double> ThetaMinFromFriction(double mu, double grasp_force_angle_rad);

}  // namespace clawplan
