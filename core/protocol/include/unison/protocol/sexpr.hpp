#pragma once
// The s-expression lexer and a light tree over it: the one tokenizer that every rcssserver text
// (player/coach/trainer datagrams, monitor show/dispinit, rcg/rcl log lines) goes through.
//
// rcssserver texts are s-expressions of atoms and double-quoted strings, e.g.
//   (see 12 ((f c) 49.4 48) ((p "HELIOS_B" 3) 10.2 -5 0 0 180 170) ((b) 3.3 12))
// There are no escapes inside quoted strings (rcssserver reads up to the next '"').
// A datagram is a C string: everything from the first NUL on is ignored (this also strips the
// trailing NUL the server and clients send).

#include <cstddef>
#include <cstdint>
#include <initializer_list>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "unison/base/expected.hpp"

namespace unison::protocol {

enum class TokenKind : std::uint8_t {
  Open,    ///< '('
  Close,   ///< ')'
  Atom,    ///< a run of bytes that are not whitespace, '(', ')' or '"'
  String,  ///< "..."; text() is the content without the quotes
  End,     ///< end of input
  Error,   ///< unterminated string; offset = its opening quote
};

struct Token {
  TokenKind kind = TokenKind::End;
  std::string_view text{};   ///< view into the input (Open/Close: the bracket itself)
  std::uint32_t offset = 0;  ///< byte offset in the input of the token's first byte
};

namespace detail {
std::optional<double> parse_double_slow(std::string_view s);
std::optional<long long> parse_int_slow(std::string_view s);
// Exact powers of ten representable in a double (10^0 .. 10^15 are all the fast path needs).
inline constexpr double kExactPow10[] = {1e0, 1e1, 1e2,  1e3,  1e4,  1e5,  1e6,  1e7,
                                         1e8, 1e9, 1e10, 1e11, 1e12, 1e13, 1e14, 1e15};
inline bool is_digit(char c) { return static_cast<unsigned char>(c - '0') < 10; }

/// Byte classes of the lexer: one table load per byte instead of a chain of comparisons.
inline constexpr std::uint8_t kSpace = 1;  ///< ' ' \t \n \r \f \v (rcssserver's parsers skip these)
inline constexpr std::uint8_t kDelim = 2;  ///< ends an atom: a space, '(', ')' or '"'
struct CharClasses {
  std::uint8_t c[256] = {};
  constexpr CharClasses() {
    for (unsigned char s : {' ', '\t', '\n', '\r', '\f', '\v'}) c[s] = kSpace | kDelim;
    for (unsigned char d : {'(', ')', '"'}) c[d] = kDelim;
  }
};
inline constexpr CharClasses kCharClasses{};
inline bool has_class(char ch, std::uint8_t cls) {
  return (kCharClasses.c[static_cast<unsigned char>(ch)] & cls) != 0;
}
}  // namespace detail

/// Non-allocating tokenizer over a string_view (which must outlive the tokens). next() is defined
/// inline: it runs once per token of every message, and the typed parsers call it directly.
class Lexer {
 public:
  /// Cuts `input` at its first NUL (C-string semantics of rcssserver).
  explicit Lexer(std::string_view input);

  /// The next token; End once the input is exhausted (and on every later call).
  Token next() {
    const char* const b = in_.data();
    const std::uint32_t n = static_cast<std::uint32_t>(in_.size());
    std::uint32_t p = pos_;
    while (p < n && detail::has_class(b[p], detail::kSpace)) ++p;
    if (p >= n) {
      pos_ = n;
      return Token{TokenKind::End, {}, n};
    }
    const char c = b[p];
    if (c == '(' || c == ')') {
      pos_ = p + 1;
      return Token{c == '(' ? TokenKind::Open : TokenKind::Close, std::string_view(b + p, 1), p};
    }
    if (c == '"') return string_token(p);
    std::uint32_t e = p + 1;
    while (e < n && !detail::has_class(b[e], detail::kDelim)) ++e;
    pos_ = e;
    return Token{TokenKind::Atom, std::string_view(b + p, e - p), p};
  }
  /// Shortcuts for the typed parsers' hot loops, scanning and converting a number in one pass.
  /// When the next token is an atom of the form [-]digits[.digits] with 1 to 15 digits (resp.
  /// [-]digits with 1 to 9 digits), it is consumed, its value stored and true returned; else
  /// nothing is consumed and false returned. They only save work: next() followed by
  /// parse_double / parse_int (or std::from_chars for an int) gives the same value for these
  /// tokens and also handles every other form, so callers fall back to it.
  bool next_short_number(double& out) {
    std::uint64_t m = 0;
    int frac = 0;
    bool neg = false;
    const std::uint32_t end = scan_short_number(m, frac, neg, 15, true);
    if (end == 0) return false;
    // Exact: see parse_double. m < 10^15, so the signed conversion (one instruction) is exact.
    const double v = static_cast<double>(static_cast<std::int64_t>(m)) / detail::kExactPow10[frac];
    out = neg ? -v : v;
    pos_ = end;
    return true;
  }
  bool next_short_int(int& out) {
    std::uint64_t m = 0;
    int frac = 0;
    bool neg = false;
    const std::uint32_t end = scan_short_number(m, frac, neg, 9, false);
    if (end == 0) return false;
    out = neg ? -static_cast<int>(m) : static_cast<int>(m);
    pos_ = end;
    return true;
  }
  /// Consumes `bracket` ('(' or ')') when it is the next token and stores its offset; else
  /// consumes nothing (but blanks) and returns false. Same as next() for that token, without
  /// building a Token.
  bool next_bracket(char bracket, std::uint32_t& offset) {
    const auto n = static_cast<std::uint32_t>(in_.size());
    std::uint32_t p = pos_;
    while (p < n && detail::has_class(in_[p], detail::kSpace)) ++p;
    pos_ = p;
    if (p >= n || in_[p] != bracket) return false;
    offset = p;
    pos_ = p + 1;
    return true;
  }
  /// The next token without consuming it.
  Token peek() {
    const std::uint32_t save = pos_;
    Token t = next();
    pos_ = save;
    return t;
  }
  /// The (NUL-truncated) input the lexer reads.
  [[nodiscard]] std::string_view input() const { return in_; }
  /// Offset of the next unread byte.
  [[nodiscard]] std::uint32_t position() const { return pos_; }
  /// Continues reading at byte `offset` (clamped to the input), e.g. at the offset of a node of an
  /// SExprTree built over the same input.
  void seek(std::uint32_t offset) {
    pos_ = offset < in_.size() ? offset : static_cast<std::uint32_t>(in_.size());
  }

 private:
  Token string_token(std::uint32_t quote);  ///< "..." starting at `quote` (rare: out of line)

  /// Scans a short number token (see next_short_number); returns the offset one past it, 0 if the
  /// next token is not one. Skipped blanks are consumed either way (next() would skip them too).
  std::uint32_t scan_short_number(std::uint64_t& m, int& frac, bool& neg, int max_digits, bool allow_point) {
    const char* const b = in_.data();
    const auto n = static_cast<std::uint32_t>(in_.size());
    std::uint32_t p = pos_;
    while (p < n && detail::has_class(b[p], detail::kSpace)) ++p;
    pos_ = p;
    if (p < n && b[p] == '-') neg = true, ++p;
    const std::uint32_t first = p;
    for (; p < n && detail::is_digit(b[p]); ++p) m = m * 10 + static_cast<unsigned>(b[p] - '0');
    std::uint32_t digits = p - first;
    if (allow_point && p < n && b[p] == '.') {
      const std::uint32_t f = ++p;
      for (; p < n && detail::is_digit(b[p]); ++p) m = m * 10 + static_cast<unsigned>(b[p] - '0');
      frac = static_cast<int>(p - f);
      if (frac == 0) return 0;  // "5." is not a number for rcssserver: leave it to the slow path
      digits += p - f;
    }
    if (digits == 0 || digits > static_cast<std::uint32_t>(max_digits)) return 0;
    if (p < n && !detail::has_class(b[p], detail::kDelim)) return 0;  // e.g. "1e-05", "12abc"
    return p;
  }

  std::string_view in_;
  std::uint32_t pos_ = 0;
};

/// Strips everything from the first NUL on.
std::string_view truncate_at_nul(std::string_view s);

/// Human-readable description of a token for error messages: "')'", "atom 'foo'", "end of input".
std::string describe(const Token& t);

enum class NodeKind : std::uint8_t { List, Atom, String };

/// One node of an SExprTree (stored flat; children linked by index).
struct SNode {
  NodeKind kind = NodeKind::List;
  std::uint32_t offset = 0;        ///< byte offset of '(' / first byte of the atom / the quote
  std::uint32_t first_child = 0;   ///< index of the first child, 0 = none (lists only)
  std::uint32_t next_sibling = 0;  ///< index of the next sibling, 0 = none
  std::uint32_t child_count = 0;   ///< number of children (lists only)
  std::uint32_t end_offset = 0;    ///< offset one past the closing ')' / the last byte
  std::string_view text{};         ///< atom text / string content (without quotes)
};

class SExprTree;

/// A cheap view of one node: valid while its tree lives.
class SExpr {
 public:
  SExpr() = default;
  SExpr(const SExprTree* tree, std::uint32_t index) : tree_(tree), index_(index) {}

  [[nodiscard]] bool valid() const { return tree_ != nullptr; }
  [[nodiscard]] NodeKind kind() const;
  [[nodiscard]] bool is_list() const { return kind() == NodeKind::List; }
  [[nodiscard]] bool is_atom() const { return kind() == NodeKind::Atom; }
  [[nodiscard]] bool is_string() const { return kind() == NodeKind::String; }
  /// Atom text or string content; empty for lists.
  [[nodiscard]] std::string_view text() const;
  /// The exact source bytes of this node (for a list: from '(' to ')' inclusive).
  [[nodiscard]] std::string_view source() const;
  [[nodiscard]] std::uint32_t offset() const;
  [[nodiscard]] std::size_t size() const;  ///< number of children (0 for atoms)
  [[nodiscard]] bool empty() const { return size() == 0; }
  /// i-th child (O(i)); invalid SExpr when out of range.
  [[nodiscard]] SExpr operator[](std::size_t i) const;
  [[nodiscard]] SExpr first() const;
  [[nodiscard]] SExpr next() const;  ///< next sibling, invalid at the end
  /// True for an atom whose text equals s.
  [[nodiscard]] bool is(std::string_view s) const { return valid() && is_atom() && text() == s; }
  /// Number of an atom; nullopt for lists, strings and non-numbers.
  [[nodiscard]] std::optional<double> as_double() const;
  [[nodiscard]] std::optional<long long> as_int() const;
  /// The list's first child when it is an atom (its "head", e.g. "see"), else "".
  [[nodiscard]] std::string_view head() const;

  class iterator {
   public:
    iterator(const SExprTree* t, std::uint32_t i) : tree_(t), index_(i) {}
    SExpr operator*() const { return SExpr(tree_, index_); }
    iterator& operator++();
    friend bool operator==(const iterator& a, const iterator& b) { return a.index_ == b.index_; }

   private:
    const SExprTree* tree_;
    std::uint32_t index_;
  };
  [[nodiscard]] iterator begin() const;
  [[nodiscard]] iterator end() const { return iterator(tree_, 0); }

 private:
  const SExprTree* tree_ = nullptr;
  std::uint32_t index_ = 0;
};

/// A parsed text: node 0 is a synthetic list holding the top-level expressions (so a datagram of
/// several commands "(turn 0)(done)" has two roots). Reusable: parse() clears and refills.
class SExprTree {
 public:
  /// Parses `text` (NUL-truncated). `text` must outlive the tree. Errors:
  /// "unexpected ')' at offset 17", "unterminated string at offset 40",
  /// "unbalanced: 2 '(' not closed at end", "nesting deeper than 64 at offset 9".
  Expected<void> parse(std::string_view text);

  [[nodiscard]] SExpr root() const { return SExpr(this, 0); }
  /// Top-level expressions.
  [[nodiscard]] std::size_t size() const { return nodes_.empty() ? 0 : nodes_[0].child_count; }
  [[nodiscard]] SExpr operator[](std::size_t i) const { return root()[i]; }
  [[nodiscard]] const SNode& node(std::uint32_t i) const { return nodes_[i]; }
  [[nodiscard]] std::string_view input() const { return input_; }

  static constexpr int kMaxDepth = 64;  ///< deeper nesting is refused (no real message nests > 6)

 private:
  std::vector<SNode> nodes_;
  std::vector<std::uint32_t> stack_;  ///< open lists' indices while parsing
  std::vector<std::uint32_t> last_;   ///< last child of each open list
  std::string_view input_;
};

/// Parses a whole text into a tree.
Expected<SExprTree> parse_sexpr(std::string_view text);

/// Numbers as rcssserver writes them ("12", "-0.5", "1e-05", "0.0008"); the whole string must be
/// the number. Exactly rounded.
///
/// Inline fast path (Clinger): [-+]digits[.digits] with at most 15 digits in all. The digits
/// form an exact integer m < 10^15 < 2^53 and 10^k is exact, so the one division m / 10^k is
/// correctly rounded. Every number of a see, sense_body or show takes this path (~10 instructions
/// a byte, no call); exponents, long mantissas, inf/nan go to std::from_chars (also exact).
inline std::optional<double> parse_double(std::string_view s) {
  const char* p = s.data();
  const char* const e = p + s.size();
  bool neg = false;
  if (p != e && (*p == '-' || *p == '+')) neg = *p++ == '-';
  const char* const first = p;
  std::uint64_t m = 0;  // may wrap for > 19 digits; such numbers leave the fast path below
  for (; p != e && detail::is_digit(*p); ++p) m = m * 10 + static_cast<unsigned>(*p - '0');
  std::ptrdiff_t digits = p - first;
  std::ptrdiff_t frac = 0;
  if (p != e && *p == '.') {
    const char* const f = ++p;
    for (; p != e && detail::is_digit(*p); ++p) m = m * 10 + static_cast<unsigned>(*p - '0');
    frac = p - f;
    if (frac == 0) return detail::parse_double_slow(s);  // "5.": refused there, as rcssserver does
    digits += frac;
  }
  if (p == e && digits > 0 && digits <= 15) {
    const double v = static_cast<double>(static_cast<std::int64_t>(m)) / detail::kExactPow10[frac];
    return neg ? -v : v;
  }
  return detail::parse_double_slow(s);
}

/// A decimal integer ("12", "-3", "+4"); the whole string must be the number.
inline std::optional<long long> parse_int(std::string_view s) {
  const char* p = s.data();
  const char* const e = p + s.size();
  bool neg = false;
  if (p != e && (*p == '-' || *p == '+')) neg = *p++ == '-';
  const char* const first = p;
  long long v = 0;
  for (; p != e && p - first < 18 && detail::is_digit(*p); ++p) v = v * 10 + (*p - '0');
  if (p == e && p != first) return neg ? -v : v;
  return detail::parse_int_slow(s);  // long numbers (range check) and errors
}

}  // namespace unison::protocol
