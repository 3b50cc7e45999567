#pragma once
// Small helpers shared by the message parsers and serializers (not installed).

#include <string>
#include <string_view>

#include "unison/base/expected.hpp"
#include "unison/protocol/number.hpp"
#include "unison/protocol/sexpr.hpp"

namespace unison::protocol::detail {

/// "expected <what> at offset N, got '<token>'" (or "... got end of list").
inline Unexpected expected_at(const SExpr& e, std::string_view what, std::uint32_t fallback_offset = 0) {
  std::string m = "expected ";
  m.append(what);
  if (!e.valid()) {
    m += " at offset " + std::to_string(fallback_offset) + ", got end of list";
    return unexpected(std::move(m));
  }
  m += " at offset " + std::to_string(e.offset()) + ", got ";
  if (e.is_list()) {
    std::string_view src = e.source();
    m += "'" + std::string(src.substr(0, 40)) + (src.size() > 40 ? "...'" : "'");
  } else if (e.is_string()) {
    m += "string \"" + std::string(e.text().substr(0, 40)) + "\"";
  } else {
    m += "'" + std::string(e.text().substr(0, 40)) + "'";
  }
  return unexpected(std::move(m));
}

/// Offset just before the end of a list (for "missing argument" errors).
inline std::uint32_t end_of(const SExpr& list) {
  std::string_view s = list.source();
  return list.offset() + static_cast<std::uint32_t>(s.empty() ? 0 : s.size() - 1);
}

inline bool num(const SExpr& e, double& out) {
  if (!e.valid() || !e.is_atom()) return false;
  auto v = parse_double(e.text());
  if (!v) return false;
  out = *v;
  return true;
}
inline bool num(const SExpr& e, int& out) {
  if (!e.valid() || !e.is_atom()) return false;
  auto v = parse_int(e.text());
  if (!v || *v < -2147483647LL || *v > 2147483647LL) return false;
  out = static_cast<int>(*v);
  return true;
}

inline void append_str(std::string& out, std::string_view s) { out.append(s.data(), s.size()); }
inline void append_quoted(std::string& out, std::string_view s) {
  out += '"';
  append_str(out, s);
  out += '"';
}
/// A string is written as a bare atom when it lexes back as one atom, else quoted.
bool is_plain_atom(std::string_view s);

}  // namespace unison::protocol::detail
