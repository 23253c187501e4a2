// SteepContacts: the contacts that some drag in the wall plane can grasp.
//
// The planner asks EvaluateGrasp (spec steps 7-8) for every searched yaw
// and secondary claw, and its drags all lie in the wall plane (d.z = 0).
// For such a unit d, n.(-d) <= |n_xy|, so a contact whose normal is too
// close to the wall's normal fails the angle test pi/2 - acos(n.(-d)) >=
// theta_min for every one of them. On rough walls that is most contacts;
// filtering them once per scan instead of once per drag is exact, not an
// approximation.
#pragma once

#include "clawplan/discriminator/discriminator_3d.h"

namespace clawplan {

// The contacts of `set` whose horizontal normal component |n_xy| reaches
// cos(pi/2 - theta_min) (less a margin of 1e-9, far beyond rounding), in
// their original order; stats and the contactable-triangle count are
// copied unchanged. Promise: for every d with d.z = 0 and d != 0,
// EvaluateGrasp(SteepContacts(set, t), n, d, t, threads) has the same
// graspable triangles (in the same order) and points as
// EvaluateGrasp(set, n, d, t, threads). A theta_min outside [0, pi/2)
// keeps every contact.
ContactSet SteepContacts(const ContactSet& set, double theta_min_rad);

}  // namespace clawplan
