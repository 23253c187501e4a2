#include "clawplan/claw/claw_model_json.h"

#include <cerrno>
#include <cmath>
#include <cstring>
#include <fstream>
#include <initializer_list>
#include <sstream>

#include <nlohmann/json.hpp>

#include "clawplan/number_text.h"
#include "clawplan/units.h"

namespace clawplan {
namespace {

using Json = nlohmann::json;

// Claw file messages quote values with 17 significant digits.
constexpr int kMessageDigits = 17;

std::string KnownList(std::initializer_list<const char*> known) {
  std::string s;
  for (const char* k : known) {
    if (!s.empty()) s += ", ";
    s += k;
  }
  return s;
}

// INVALID_ARGUMENT for any key of `object` not in `known` ("$comment"
// included).
Status CheckKeys(const std::string& prefix, const std::string& path, const Json& object,
                 std::initializer_list<const char*> known) {
  for (const auto& item : object.items()) {
    bool found = false;
    for (const char* k : known) found = found || item.key() == k;
    if (!found) {
      return InvalidArgument(prefix + "unknown key '" + path + item.key() +
                             "' (known: " + KnownList(known) + ")");
    }
  }
  return Status::Ok();
}

std::string TypeName(const Json& v) { return v.type_name(); }

// Reads a finite number at `key` of `object` into `out` when present.
Status ReadNumber(const std::string& prefix, const std::string& path, const Json& object,
                  const char* key, double* out) {
  const auto it = object.find(key);
  if (it == object.end()) return Status::Ok();
  if (!it->is_number()) {
    return InvalidArgument(prefix + path + key + ": expected a number (got " + TypeName(*it) + ")");
  }
  const double v = it->get<double>();
  if (!std::isfinite(v)) return InvalidArgument(prefix + path + key + ": must be finite");
  *out = v;
  return Status::Ok();
}

// A number that must be > 0 (strict) or >= 0.
Status ReadPositive(const std::string& prefix, const std::string& path, const Json& object,
                    const char* key, bool strict, double* out) {
  double v = *out;
  CLAWPLAN_RETURN_IF_ERROR(ReadNumber(prefix, path, object, key, &v));
  if (strict ? !(v > 0) : !(v >= 0)) {
    return InvalidArgument(prefix + path + key + ": must be " + (strict ? "> 0" : ">= 0") +
                           " (got " + NumberTextDigits(v, kMessageDigits) + ")");
  }
  *out = v;
  return Status::Ok();
}

// An angle in degrees within [0, max_deg) or [0, max_deg], stored in radians.
Status ReadDegrees(const std::string& prefix, const Json& object, const char* key, double max_deg,
                   bool max_included, double* out_rad) {
  const auto it = object.find(key);
  if (it == object.end()) return Status::Ok();
  double deg = 0;
  CLAWPLAN_RETURN_IF_ERROR(ReadNumber(prefix, "", object, key, &deg));
  if (!(deg >= 0 && (max_included ? deg <= max_deg : deg < max_deg))) {
    return InvalidArgument(prefix + key + ": must be in [0, " +
                           NumberTextDigits(max_deg, kMessageDigits) + (max_included ? "]" : ")") +
                           " degrees (got " + NumberTextDigits(deg, kMessageDigits) + ")");
  }
  *out_rad = DegToRad(deg);
  return Status::Ok();
}

Status ReadVector2(const std::string& prefix, const std::string& path, const Json& object,
                   const char* key, Eigen::Vector2d* out) {
  const auto it = object.find(key);
  if (it == object.end()) return Status::Ok();
  if (!it->is_array() || it->size() != 2 || !(*it)[0].is_number() || !(*it)[1].is_number()) {
    return InvalidArgument(prefix + path + key + ": expected [u, v], two numbers (got " +
                           it->dump() + ")");
  }
  const Eigen::Vector2d v((*it)[0].get<double>(), (*it)[1].get<double>());
  if (!v.allFinite()) return InvalidArgument(prefix + path + key + ": must be finite");
  *out = v;
  return Status::Ok();
}

Status ReadArm(const std::string& prefix, const std::string& path, const Json& arm,
               SecondaryClawModel* out) {
  if (!arm.is_object()) {
    return InvalidArgument(prefix + path.substr(0, path.size() - 1) + ": expected an object (got " +
                           TypeName(arm) + ")");
  }
  CLAWPLAN_RETURN_IF_ERROR(
      CheckKeys(prefix, path, arm, {"offset_m", "drag_direction", "hook_count", "hook_spacing_m"}));
  CLAWPLAN_RETURN_IF_ERROR(ReadVector2(prefix, path, arm, "offset_m", &out->arm_offset_m));
  CLAWPLAN_RETURN_IF_ERROR(ReadVector2(prefix, path, arm, "drag_direction", &out->drag_direction));
  if (out->drag_direction.norm() == 0 || !std::isfinite(out->drag_direction.norm())) {
    return InvalidArgument(prefix + path + "drag_direction: must be non-zero");
  }
  if (const auto it = arm.find("hook_count"); it != arm.end()) {
    const bool integer = it->is_number_integer() || it->is_number_unsigned();
    const long long n = integer ? it->get<long long>() : 0;
    if (!integer || n < 1 || n > 10000) {
      return InvalidArgument(prefix + path +
                             "hook_count: expected a whole number in [1, 10000] (got " +
                             it->dump() + ")");
    }
    out->hook_count = static_cast<int>(n);
  }
  CLAWPLAN_RETURN_IF_ERROR(
      ReadPositive(prefix, path, arm, "hook_spacing_m", /*strict=*/false, &out->hook_spacing_m));
  if (out->hook_count > 1 && !(out->hook_spacing_m > 0)) {
    return InvalidArgument(prefix + path + "hook_spacing_m: must be > 0 when hook_count > 1");
  }
  return Status::Ok();
}

Json Pair(const Eigen::Vector2d& v) { return Json::array({v.x(), v.y()}); }

}  // namespace

Result<ClawModel> ParseClawModelJson(std::string_view text, std::string_view name) {
  const std::string prefix = std::string(name) + ": ";
  Json doc;
  try {
    doc = Json::parse(text.begin(), text.end());
  } catch (const Json::parse_error& e) {
    return InvalidArgument(prefix + "not valid JSON: " + e.what());
  }
  if (!doc.is_object()) {
    return InvalidArgument(prefix + "expected a JSON object (got " + TypeName(doc) + ")");
  }
  CLAWPLAN_RETURN_IF_ERROR(
      CheckKeys(prefix, "", doc,
                {"hook_tip_radius_m", "stroke_m", "driving_force_n", "mass_kg",
                 "friction_coefficient", "theta_min_deg", "grasp_force_angle_deg", "arms"}));
  ClawModel m;
  CLAWPLAN_RETURN_IF_ERROR(
      ReadPositive(prefix, "", doc, "hook_tip_radius_m", true, &m.hook_tip_radius_m));
  CLAWPLAN_RETURN_IF_ERROR(ReadPositive(prefix, "", doc, "stroke_m", true, &m.stroke_m));
  CLAWPLAN_RETURN_IF_ERROR(
      ReadPositive(prefix, "", doc, "driving_force_n", true, &m.driving_force_n));
  CLAWPLAN_RETURN_IF_ERROR(ReadPositive(prefix, "", doc, "mass_kg", true, &m.mass_kg));
  CLAWPLAN_RETURN_IF_ERROR(
      ReadPositive(prefix, "", doc, "friction_coefficient", false, &m.friction_coefficient));
  CLAWPLAN_RETURN_IF_ERROR(ReadDegrees(prefix, doc, "theta_min_deg", 90, false, &m.theta_min_rad));
  CLAWPLAN_RETURN_IF_ERROR(
      ReadDegrees(prefix, doc, "grasp_force_angle_deg", 90, true, &m.grasp_force_angle_rad));
  if (const auto arms = doc.find("arms"); arms != doc.end()) {
    if (!arms->is_object()) {
      return InvalidArgument(prefix + "arms: expected an object (got " + TypeName(*arms) + ")");
    }
    CLAWPLAN_RETURN_IF_ERROR(
        CheckKeys(prefix, "arms.", *arms, {"upper", "lower", "left", "right"}));
    for (int i = 0; i < kSecondaryClawCount; ++i) {
      const auto arm = arms->find(SecondaryClawName(i));
      if (arm == arms->end()) continue;
      CLAWPLAN_RETURN_IF_ERROR(
          ReadArm(prefix, std::string("arms.") + SecondaryClawName(i) + ".", *arm, &m.claws[i]));
    }
  }
  if (Status s = ValidateClawModel(m); !s.ok()) return InvalidArgument(prefix + s.message());
  return m;
}

Result<ClawModel> ReadClawModelFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    const int err = errno;
    if (err == ENOENT) return NotFound(path + ": no such file");
    return Status(StatusCode::kUnavailable, path + ": cannot open: " + std::strerror(err));
  }
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) return Status(StatusCode::kUnavailable, path + ": read failed");
  return ParseClawModelJson(text.str(), path);
}

std::string ClawModelToJson(const ClawModel& m) {
  Json doc = Json::object();
  doc["hook_tip_radius_m"] = m.hook_tip_radius_m;
  doc["stroke_m"] = m.stroke_m;
  doc["driving_force_n"] = m.driving_force_n;
  doc["mass_kg"] = m.mass_kg;
  doc["friction_coefficient"] = m.friction_coefficient;
  doc["theta_min_deg"] = RadToDegRoundTrip(m.theta_min_rad);
  doc["grasp_force_angle_deg"] = RadToDegRoundTrip(m.grasp_force_angle_rad);
  Json arms = Json::object();
  for (int i = 0; i < kSecondaryClawCount; ++i) {
    const SecondaryClawModel& c = m.claws[i];
    arms[SecondaryClawName(i)] = Json{{"offset_m", Pair(c.arm_offset_m)},
                                      {"drag_direction", Pair(c.drag_direction)},
                                      {"hook_count", c.hook_count},
                                      {"hook_spacing_m", c.hook_spacing_m}};
  }
  doc["arms"] = std::move(arms);
  return doc.dump(2) + "\n";
}

}  // namespace clawplan
