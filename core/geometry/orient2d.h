// Exact 2D orientation predicate.
//
// The discriminator decides which of a triangle's two candidate ball centres
// faces the robot (+z) from the sign of m_z, the z component of the
// triangle's normal. Deciding that sign from a rounded normal makes results
// depend on where the cloud sits (its local origin), so the spec requires an
// exact predicate on the stored coordinates.
#pragma once

namespace clawplan {

// Returns +1 if (a, b, c) turn counter-clockwise in the x-y plane, -1 if
// clockwise and 0 if the three points are exactly collinear, where
// orientation is the sign of (b - a) x (c - a) evaluated exactly on the
// given doubles (no rounding anywhere). Inputs must be finite.
//
// A floating-point filter answers almost every call; only near-degenerate
// inputs fall back to error-free expansion arithmetic.
int Orient2dSign(double ax, double ay, double bx, double by, double cx, double cy);

// The same predicate computed only with exact expansion arithmetic (no
// filter). Slower; exposed so tests can check the filter against it.
int Orient2dSignExact(double ax, double ay, double bx, double by, double cx, double cy);

}  // namespace clawplan
