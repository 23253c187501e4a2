#include "clawplan/profile/profile.h"

#include <algorithm>
#include <cmath>

namespace clawplan {

Status ValidateProfile(const Profile& profile, std::string_view what) {
  const std::string name(what);
  if (profile.size() < 2) {
    return InvalidArgument(name + " needs at least 2 samples (got " +
                           std::to_string(profile.size()) + ")");
  }
  for (std::size_t i = 0; i < profile.size(); ++i) {
    const ProfilePoint& p = profile.points[i];
    if (!std::isfinite(p.u)) {
      return InvalidArgument(name + " sample " + std::to_string(i) + " has a non-finite u");
    }
    if (!std::isfinite(p.v)) {
      return InvalidArgument(name + " sample " + std::to_string(i) + " has a non-finite v");
    }
  }
  return Status::Ok();
}

bool RunsTopToBottom(const Profile& profile) {
  if (profile.empty()) return false;
  return profile.points.back().v < profile.points.front().v;
}

Profile OrderBottomToTop(const Profile& profile, bool* reversed) {
  const bool flip = RunsTopToBottom(profile);
  if (reversed != nullptr) *reversed = flip;
  Profile out = profile;
  if (flip) std::reverse(out.points.begin(), out.points.end());
  return out;
}

}  // namespace clawplan
