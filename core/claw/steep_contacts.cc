#include "claw/steep_contacts.h"

#include <cmath>
#include <numbers>

namespace clawplan {

ContactSet SteepContacts(const ContactSet& set, double theta_min_rad) {
  if (!(theta_min_rad >= 0 && theta_min_rad < std::numbers::pi / 2)) return set;
  // The same threshold as EvaluateGrasp's own prefilter: below it the
  // literal test fails by more than 1e-9 in the cosine.
  const double keep_from = std::cos(std::numbers::pi / 2 - theta_min_rad) - 1e-9;
  ContactSet out;
  out.stats = set.stats;
  out.contactable_triangle_count = set.contactable_triangle_count;
  for (const Contact& c : set.contacts) {
    if (std::hypot(c.normal.x(), c.normal.y()) >= keep_from) out.contacts.push_back(c);
  }
  return out;
}

}  // namespace clawplan
