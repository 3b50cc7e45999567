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
  std::string_view text{};  ///< view into the input (Open/Close: the bracket itself)
  std::uint32_t offset = 0; ///< byte offset in the input of the token's first byte
};

/// Non-allocating tokenizer over a string_view (which must outlive the tokens).
class Lexer {
 public:
  /// Cuts `input` at its first NUL (C-string semantics of rcssserver).
  explicit Lexer(std::string_view input);

  /// The next token; End once the input is exhausted (and on every later call).
  Token next();
  /// The next token without consuming it.
  Token peek();
  /// The (NUL-truncated) input the lexer reads.
  [[nodiscard]] std::string_view input() const { return in_; }
  /// Offset of the next unread byte.
  [[nodiscard]] std::uint32_t position() const { return pos_; }

 private:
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
/// the number. Exactly rounded (a fast path for short decimals, std::from_chars otherwise).
std::optional<double> parse_double(std::string_view s);
std::optional<long long> parse_int(std::string_view s);

}  // namespace unison::protocol
