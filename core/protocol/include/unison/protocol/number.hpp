#pragma once
// Numbers as rcssserver prints them: C++ ostream defaults (std::ostream << double), i.e. printf
// "%g" with 6 significant digits, no trailing zeros, exponent form below 1e-4 or from 1e6 on
// ("0.0008", "1e-05", "125.096", "130600", "-0"). Every serializer of this library uses these.

#include <string>
#include <string_view>

namespace unison::protocol {

/// Appends `v` formatted like `std::ostream << v` with default flags (precision 6).
void append_number(std::string& out, double v);
/// Appends an integer in decimal.
void append_int(std::string& out, long long v);
/// `v` formatted like `std::ostream << v`.
std::string format_number(double v);

}  // namespace unison::protocol
