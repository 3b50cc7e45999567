#include "unison/protocol/number.hpp"

#include <charconv>
#include <cmath>
#include <cstdio>

namespace unison::protocol {

void append_number(std::string& out, double v) {
  // Integral values of moderate size are the common case (cycle counts, "0", "130600"): print
  // them directly. %g prints an integer below 1e6 without exponent and without a point.
  if (v > -1e6 && v < 1e6 && v == static_cast<double>(static_cast<long long>(v)) && !(v == 0.0 && std::signbit(v))) {
    append_int(out, static_cast<long long>(v));
    return;
  }
  // The general case is exactly ostream's: libstdc++ formats a double with default flags through
  // vsnprintf("%.*g", precision=6).
  char buf[32];
  const int n = std::snprintf(buf, sizeof buf, "%.6g", v);
  if (n > 0) out.append(buf, static_cast<std::size_t>(n < static_cast<int>(sizeof buf) ? n : sizeof buf - 1));
}

void append_int(std::string& out, long long v) {
  char buf[24];
  auto [ptr, ec] = std::to_chars(buf, buf + sizeof buf, v);
  (void)ec;
  out.append(buf, ptr);
}

std::string format_number(double v) {
  std::string s;
  append_number(s, v);
  return s;
}

}  // namespace unison::protocol
