#include "unison/protocol/number.hpp"

#include "parse_util.hpp"

#include <charconv>
#include <cmath>
#include <cstdint>

namespace unison::protocol {

namespace {

// Exact powers of ten (all below 2^53).
constexpr double kPow10[] = {1e0, 1e1, 1e2, 1e3, 1e4, 1e5, 1e6, 1e7, 1e8, 1e9};

// The two-digit pairs "00".."99", so that six digits are written with three table copies.
constexpr char kDigitPairs[] =
    "00010203040506070809101112131415161718192021222324252627282930313233343536373839"
    "40414243444546474849505152535455565758596061626364656667686970717273747576777879"
    "8081828384858687888990919293949596979899";

/// The fast path of %.6g for 1e-4 <= |v| < 1e6, the range %g prints without an exponent (almost
/// every number of a see, sense_body or show), writing at p. Returns nullptr when it cannot be
/// sure of the exactly rounded result; the caller then uses the general formatter.
///
/// Why it is exact: with X = floor(log10|v|) and k = 5 - X (0..9), s = |v| * 10^k lies in
/// [1e5, 1e6) and is computed with one rounding (10^k is exact), i.e. an error below 2^-33 ~ 1.2e-10.
/// Unless the fraction of s is within 1e-9 of one half, rounding s to the nearest integer gives
/// the same six digits as rounding the exact binary value (what printf does); near-ties are left
/// to the general formatter.
char* write_fixed6(char* p, double v) {
  const double a = std::fabs(v);
  int x = 0;  // decimal exponent of a: 10^x <= a < 10^(x+1)
  if (a >= 1e5) {
    x = 5;
  } else if (a >= 1e4) {
    x = 4;
  } else if (a >= 1e3) {
    x = 3;
  } else if (a >= 1e2) {
    x = 2;
  } else if (a >= 1e1) {
    x = 1;
  } else if (a >= 1e0) {
    x = 0;
  } else if (a >= 1e-1) {
    x = -1;
  } else if (a >= 1e-2) {
    x = -2;
  } else if (a >= 1e-3) {
    x = -3;
  } else {
    x = -4;  // a >= 1e-4 was checked by the caller
  }
  const double s = a * kPow10[5 - x];
  if (!(s >= 1e5 && s < 1e6)) return nullptr;  // a classified at a power-of-ten boundary
  const double fl = std::floor(s);
  const double frac = s - fl;
  if (frac > 0.5 - 1e-9 && frac < 0.5 + 1e-9) return nullptr;
  auto digits = static_cast<std::uint32_t>(fl) + (frac > 0.5 ? 1u : 0u);
  if (digits == 1000000u) {  // rounded up to the next power of ten: 999999.7 -> 1e+06
    digits = 100000u;
    ++x;
    if (x >= 6) return nullptr;  // exponent form: left to the general formatter
  }
  // Six digits d0..d5 of the value d0.d1d2d3d4d5 * 10^x; %g drops trailing zeros.
  char d[6];
  std::uint32_t hi = digits / 10000u, mid = (digits / 100u) % 100u, lo = digits % 100u;
  d[0] = kDigitPairs[2 * hi], d[1] = kDigitPairs[2 * hi + 1];
  d[2] = kDigitPairs[2 * mid], d[3] = kDigitPairs[2 * mid + 1];
  d[4] = kDigitPairs[2 * lo], d[5] = kDigitPairs[2 * lo + 1];
  int n = 6;
  while (n > 1 && d[n - 1] == '0') --n;
  if (v < 0) *p++ = '-';
  if (x >= 0) {  // x+1 integer digits, then the fraction if any digits remain
    const int int_digits = x + 1;
    for (int i = 0; i < int_digits; ++i) *p++ = d[i];
    if (n > int_digits) {
      *p++ = '.';
      for (int i = int_digits; i < n; ++i) *p++ = d[i];
    }
  } else {  // "0.", -x-1 zeros, the significant digits
    *p++ = '0';
    *p++ = '.';
    for (int i = 0; i < -x - 1; ++i) *p++ = '0';
    for (int i = 0; i < n; ++i) *p++ = d[i];
  }
  return p;
}

}  // namespace

char* detail::write_number(char* p, double v) {
  // Integral values of moderate size are the common case (cycle counts, "0", "130600"): print
  // them directly. %g prints an integer below 1e6 without exponent and without a point.
  if (v > -1e6 && v < 1e6 && v == static_cast<double>(static_cast<long long>(v)) &&
      !(v == 0.0 && std::signbit(v))) {
    return write_int(p, static_cast<long long>(v));
  }
  const double a = std::fabs(v);
  if (a >= 1e-4 && a < 1e6) {
    if (char* e = write_fixed6(p, v)) return e;
  }
  // The general case (exponent form, near-ties, -0, inf, nan). libstdc++ formats a double with
  // default ostream flags through vsnprintf("%.*g", 6); std::to_chars with an explicit precision
  // is specified to give exactly printf's text (same rounding, "1e-05", "-0", "inf", "nan") and
  // is several times faster than snprintf.
  return std::to_chars(p, p + kMaxNumberChars, v, std::chars_format::general, 6).ptr;
}

char* detail::write_int(char* p, long long v) { return std::to_chars(p, p + 20, v).ptr; }

void append_number(std::string& out, double v) {
  char buf[detail::kMaxNumberChars];
  out.append(buf, detail::write_number(buf, v));
}

void append_int(std::string& out, long long v) {
  char buf[24];
  out.append(buf, detail::write_int(buf, v));
}

std::string format_number(double v) {
  std::string s;
  append_number(s, v);
  return s;
}

}  // namespace unison::protocol
