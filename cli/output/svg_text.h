// Text of the SVG writers: numbers as the documents print them (0.1 px
// coordinates, fixed and short decimals, lengths with units), colours, and
// XML escaping. Every function is locale-independent.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

#include "cli/output/graspable_sets.h"

namespace clawplan::svg {

// Appends v rounded to 0.1 ("12.3", "12", "-0.5").
void AppendTenths(std::string& out, double v);
std::string Tenths(double v);

// Fixed-point with `digits` decimals ("0.50").
std::string Fixed(double v, int digits);

// Like printf's %g: 6 significant digits, no trailing zeros.
std::string Short(double v);

// "#rrggbb".
std::string Hex(const Rgb& c);

// "1st", "2nd", "3rd", "4th", "11th", "21st".
std::string Ordinal(std::size_t k);

// A length of about `target` metres (> 0) rounded down to 1, 2 or 5 x 10^n.
double NiceLength(double target);

// "2 m", "5 mm", "20 µm".
std::string LengthLabel(double metres);

// "3090.0 µm".
std::string Micrometres(double metres);

// Escapes text for XML content and attribute values. Control characters
// (not allowed in XML 1.0) become spaces; bytes that are not valid UTF-8 and
// the non-characters U+FFFE / U+FFFF become '?', so that any title or file
// name yields a well-formed document.
std::string XmlText(std::string_view s);

}  // namespace clawplan::svg
