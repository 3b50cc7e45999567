#pragma once
// A minimal streaming writer for one JSON object per line, for the decision log. Building a
// nlohmann::json tree per record cost a fifth of a player's CPU (allocations, a std::map per
// object); this writes the same JSON straight into a reused buffer. Numbers use fmt's shortest
// round-trip form, strings are escaped as RFC 8259 requires.

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <optional>
#include <string>
#include <string_view>

namespace unison::logio {

class JsonLine {
 public:
  explicit JsonLine(std::string& out) : out_(out) {}

  JsonLine& begin_object() { return open('{'); }
  JsonLine& end_object() { return close('}'); }
  JsonLine& begin_array() { return open('['); }
  JsonLine& end_array() { return close(']'); }

  /// The key of the next value inside an object.
  JsonLine& key(std::string_view k) {
    comma();
    string_literal(k);
    out_ += ':';
    after_key_ = true;
    return *this;
  }

  JsonLine& value(std::string_view s) {
    comma();
    string_literal(s);
    return *this;
  }
  JsonLine& value(const char* s) { return value(std::string_view(s)); }
  JsonLine& value(bool b) {
    comma();
    out_ += b ? "true" : "false";
    return *this;
  }
  JsonLine& value(long long v) {
    comma();
    append_formatted(v);
    return *this;
  }
  JsonLine& value(int v) { return value(static_cast<long long>(v)); }
  JsonLine& value(long v) { return value(static_cast<long long>(v)); }
  /// Non-finite numbers have no JSON form: they are written as null.
  JsonLine& value(double v) {
    comma();
    if (!std::isfinite(v))
      out_ += "null";
    else
      append_formatted(v);
    return *this;
  }
  /// A number rounded to 3 decimals (the decision log's resolution), as value(round(v * 1000) /
  /// 1000) writes it (the shortest form of k / 1000 is k / 1000 with trailing zeros cut), in
  /// integer arithmetic: fmt's shortest float path was most of the log's cost.
  struct Milli {
    double v;
  };
  JsonLine& value(Milli m) {
    const double scaled = std::round(m.v * 1000.0);
    if (!std::isfinite(scaled) || std::fabs(scaled) >= 1e15) return value(scaled / 1000.0);
    comma();
    auto k = static_cast<long long>(scaled);
    if (k < 0 || (k == 0 && std::signbit(scaled))) out_ += '-';  // fmt writes -0 too
    const unsigned long long a =
        k < 0 ? 0ULL - static_cast<unsigned long long>(k) : static_cast<unsigned long long>(k);
    append_formatted(a / 1000);
    if (unsigned frac = static_cast<unsigned>(a % 1000); frac != 0) {
      char digits[4] = {'.', static_cast<char>('0' + frac / 100), static_cast<char>('0' + frac / 10 % 10),
                        static_cast<char>('0' + frac % 10)};
      std::size_t n = 4;
      while (digits[n - 1] == '0') --n;
      out_.append(digits, n);
    }
    return *this;
  }
  JsonLine& null() {
    comma();
    out_ += "null";
    return *this;
  }
  template <typename T>
  JsonLine& value(const std::optional<T>& v) {
    return v ? value(*v) : null();
  }

  template <typename T>
  JsonLine& field(std::string_view k, const T& v) {
    key(k);
    return value(v);
  }

 private:
  /// A number through a stack buffer: fmt into a back_inserter of the string pushed each
  /// character separately (measurable in a player's profile).
  template <typename N>
  void append_formatted(N v) {
    char buf[40];
    const auto r = fmt::format_to_n(buf, sizeof buf, "{}", v);
    out_.append(buf, std::min(r.size, sizeof buf));
  }
  JsonLine& open(char c) {
    comma();
    out_ += c;
    first_ = true;
    return *this;
  }
  JsonLine& close(char c) {
    out_ += c;
    first_ = false;
    return *this;
  }
  void comma() {
    if (after_key_) {
      after_key_ = false;
      return;
    }
    if (!first_) out_ += ',';
    first_ = false;
  }
  void string_literal(std::string_view s) {
    out_ += '"';
    // Keys and most values need no escape: one append.
    if (std::none_of(s.begin(), s.end(), [](char ch) {
          return ch == '"' || ch == '\\' || static_cast<unsigned char>(ch) < 0x20;
        })) {
      out_.append(s);
      out_ += '"';
      return;
    }
    for (const char ch : s) {
      const auto c = static_cast<unsigned char>(ch);
      switch (ch) {
        case '"': out_ += "\\\""; break;
        case '\\': out_ += "\\\\"; break;
        case '\n': out_ += "\\n"; break;
        case '\r': out_ += "\\r"; break;
        case '\t': out_ += "\\t"; break;
        default:
          if (c < 0x20)
            fmt::format_to(std::back_inserter(out_), "\\u{:04x}", c);
          else
            out_ += ch;
      }
    }
    out_ += '"';
  }

  std::string& out_;
  bool first_ = true;       ///< nothing written yet in the current object/array
  bool after_key_ = false;  ///< a key was written; its value needs no comma
};

}  // namespace unison::logio
