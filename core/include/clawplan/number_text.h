// Numbers as text in messages.
//
// Error messages and descriptions quote the values they are about; they do
// so through these functions, so that the same number reads the same
// wherever it is reported.
#pragma once

#include <string>

namespace clawplan {

// The shortest decimal text that reads back (strtod, from_chars) as exactly
// `v`, in fixed or scientific notation, whichever is shorter: "0.1", "1e-05",
// "100", "1.2345678901234567e+20". Non-finite values give "nan", "-nan",
// "inf" or "-inf". Never fails.
std::string NumberText(double v);

// `v` with at most `significant_digits` significant digits, as printf's
// "%.*g" (and an ostream with precision(significant_digits)) writes it:
// NumberTextDigits(0.1, 17) is "0.10000000000000001", NumberTextDigits(
// 12.345678, 6) is "12.3457"; "nan", "-nan", "inf", "-inf". For the messages
// whose wording fixed a precision before NumberText existed; new messages use
// NumberText.
std::string NumberTextDigits(double v, int significant_digits);

// `metres` in micrometres with up to 6 significant digits ("%g") and the
// unit: "4 µm", "0.5 µm", "1e+06 µm". For descriptions and messages about
// hook-scale lengths.
std::string MicrometreText(double metres);

}  // namespace clawplan
