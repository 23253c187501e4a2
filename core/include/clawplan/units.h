// Parsing of human-facing quantities into SI units.
//
// The core and the API work in metres and radians; people type "10um",
// "0.01mm", "40" (degrees). These parsers are the one place where that
// conversion happens, so the CLI, config files and tests agree.
#pragma once

#include <string>
#include <string_view>

#include "clawplan/status.h"

namespace clawplan {

enum class LengthUnit { kMetre, kMillimetre, kMicrometre };

// Metres per unit: 1, 1e-3, 1e-6.
double MetresPer(LengthUnit unit);

// "m", "mm", "um" or "µm" (case-sensitive). Anything else is
// INVALID_ARGUMENT naming the accepted spellings.
Result<LengthUnit> ParseLengthUnit(std::string_view text);

// A finite length with an optional unit suffix: "1e-5" (metres), "10um",
// "10µm", "0.01mm", "2.5e-2m". Whitespace around is ignored.
Result<double> ParseLengthMetres(std::string_view text);

// A finite number (no suffix); `what` names the quantity in errors.
Result<double> ParseNumber(std::string_view text, std::string_view what);

constexpr double kPi = 3.14159265358979323846;
constexpr double DegToRad(double deg) { return deg * (kPi / 180.0); }
constexpr double RadToDeg(double rad) { return rad * (180.0 / kPi); }

// Degrees d, within a few ulps of RadToDeg(rad), with DegToRad(d) == rad
// exactly when such a d exists (else RadToDeg(rad)); of those, the one with
// the fewest significant digits, so DegToRad(30) comes back as 30. Lets an
// angle travel as degrees (the API's theta_min_deg) and come back
// bit-identical, so a remote analysis equals a local one, and reports show
// the angle as the user typed it.
double RadToDegRoundTrip(double rad);

}  // namespace clawplan
