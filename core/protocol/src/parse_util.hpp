#pragma once
// Small helpers shared by the message parsers and serializers (not installed).

#include <string>
#include <string_view>
#include <type_traits>

#include "unison/base/expected.hpp"
#include "unison/protocol/number.hpp"
#include "unison/protocol/sexpr.hpp"

namespace unison::protocol::detail {

/// "expected <what> at offset N, got <got>" where got is "end of list", "'<atom>'", "'<list
/// source>'" or "string \"<text>\"" (each cut after 40 bytes, a list with "..."): the one error
/// text of the parsers, whether they walk an SExprTree or read tokens.
enum class Got : std::uint8_t { EndOfList, Atom, List, String };
inline Unexpected expected_got(std::string_view what, std::uint32_t offset, Got got, std::string_view text) {
  std::string m = "expected ";
  m.append(what);
  m += " at offset " + std::to_string(offset) + ", got ";
  switch (got) {
    case Got::EndOfList: m += "end of list"; break;
    case Got::String: m += "string \"" + std::string(text.substr(0, 40)) + "\""; break;
    case Got::Atom: m += "'" + std::string(text.substr(0, 40)) + "'"; break;
    case Got::List: m += "'" + std::string(text.substr(0, 40)) + (text.size() > 40 ? "...'" : "'"); break;
  }
  return unexpected(std::move(m));
}

/// "expected <what> at offset N, got '<token>'" (or "... got end of list" at fallback_offset).
inline Unexpected expected_at(const SExpr& e, std::string_view what, std::uint32_t fallback_offset = 0) {
  if (!e.valid()) return expected_got(what, fallback_offset, Got::EndOfList, {});
  if (e.is_list()) return expected_got(what, e.offset(), Got::List, e.source());
  if (e.is_string()) return expected_got(what, e.offset(), Got::String, e.text());
  return expected_got(what, e.offset(), Got::Atom, e.text());
}

/// The exact source of the list whose '(' is at `open` in `input`, up to its matching ')' (or to
/// the end of the input when it is not closed). Only used to word errors.
inline std::string_view list_source(std::string_view input, std::uint32_t open) {
  Lexer lex(input.substr(open));
  int depth = 0;
  for (Token t = lex.next(); t.kind != TokenKind::End && t.kind != TokenKind::Error; t = lex.next()) {
    if (t.kind == TokenKind::Open) ++depth;
    if (t.kind == TokenKind::Close && --depth == 0) return input.substr(open, t.offset + 1);
  }
  return input.substr(open);
}

/// expected_at for a token read from `input` by a Lexer: a ')' is the end of the enclosing list
/// (its offset is the list's end_of()), a '(' shows the whole list it opens.
inline Unexpected expected_at(std::string_view input, const Token& t, std::string_view what) {
  switch (t.kind) {
    case TokenKind::Open: return expected_got(what, t.offset, Got::List, list_source(input, t.offset));
    case TokenKind::Atom: return expected_got(what, t.offset, Got::Atom, t.text);
    case TokenKind::String: return expected_got(what, t.offset, Got::String, t.text);
    case TokenKind::Close:
    case TokenKind::End:
    case TokenKind::Error: break;
  }
  return expected_got(what, t.offset, Got::EndOfList, {});
}

/// Offset just before the end of a list (for "missing argument" errors).
inline std::uint32_t end_of(const SExpr& list) {
  std::string_view s = list.source();
  return list.offset() + static_cast<std::uint32_t>(s.empty() ? 0 : s.size() - 1);
}

/// A number atom (parse_double); false for anything else.
inline bool num_text(std::string_view text, double& out) {
  auto v = parse_double(text);
  if (!v) return false;
  out = *v;
  return true;
}
/// An integer atom in the int range; false for anything else.
inline bool num_text(std::string_view text, int& out) {
  auto v = parse_int(text);
  if (!v || *v < -2147483647LL || *v > 2147483647LL) return false;
  out = static_cast<int>(*v);
  return true;
}
template <typename T>
bool num(const SExpr& e, T& out) {
  return e.valid() && e.is_atom() && num_text(e.text(), out);
}
template <typename T>
bool num(const Token& t, T& out) {
  return t.kind == TokenKind::Atom && num_text(t.text, out);
}

/// The writers under append_number / append_int, for serializers that assemble a few fields in a
/// local buffer and append them at once (one std::string append instead of one per piece).
/// write_number writes at most kMaxNumberChars bytes ("-1.23457e+308" is 13), write_int at most 20.
inline constexpr int kMaxNumberChars = 24;
char* write_number(char* p, double v);
char* write_int(char* p, long long v);

/// Appends ' ' and each of `vals` (doubles like append_number, integers like append_int) as one
/// append.
template <typename... V>
void append_numbers(std::string& out, V... vals) {
  char buf[sizeof...(V) * (kMaxNumberChars + 1)];
  char* p = buf;
  auto one = [&p](auto v) {
    *p++ = ' ';
    if constexpr (std::is_integral_v<decltype(v)>) {
      p = write_int(p, v);
    } else {
      p = write_number(p, v);
    }
  };
  (one(vals), ...);
  out.append(buf, p);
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
