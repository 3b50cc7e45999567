#include "unison/protocol/sexpr.hpp"

#include <charconv>
#include <cmath>
#include <cstring>

#include "parse_util.hpp"

namespace unison::protocol {

std::string_view truncate_at_nul(std::string_view s) {
  const void* p = s.empty() ? nullptr : std::memchr(s.data(), '\0', s.size());
  if (p == nullptr) return s;
  return s.substr(0, static_cast<std::size_t>(static_cast<const char*>(p) - s.data()));
}

Lexer::Lexer(std::string_view input) : in_(truncate_at_nul(input)) {
  // Offsets are 32-bit; a datagram is at most 8 KB and a log line far below 4 GB.
  if (in_.size() > 0xFFFFFFF0u) in_ = in_.substr(0, 0xFFFFFFF0u);
}

Token Lexer::string_token(std::uint32_t quote) {
  // No escapes: rcssserver reads a quoted string up to the next '"'.
  const std::size_t close = in_.find('"', quote + 1);
  if (close == std::string_view::npos) {
    pos_ = static_cast<std::uint32_t>(in_.size());
    return Token{TokenKind::Error, in_.substr(quote), quote};
  }
  pos_ = static_cast<std::uint32_t>(close + 1);
  return Token{TokenKind::String, in_.substr(quote + 1, close - quote - 1), quote};
}

std::string describe(const Token& t) {
  switch (t.kind) {
    case TokenKind::Open: return "'('";
    case TokenKind::Close: return "')'";
    case TokenKind::End: return "end of input";
    case TokenKind::Error: return "unterminated string";
    case TokenKind::String: {
      std::string s = "string \"";
      s.append(t.text.substr(0, 40));
      s += '"';
      return s;
    }
    case TokenKind::Atom: {
      std::string s = "'";
      s.append(t.text.substr(0, 40));
      if (t.text.size() > 40) s += "...";
      s += '\'';
      return s;
    }
  }
  return "?";
}

// ---- tree ----

NodeKind SExpr::kind() const { return tree_->node(index_).kind; }
std::string_view SExpr::text() const { return tree_->node(index_).text; }
std::uint32_t SExpr::offset() const { return tree_->node(index_).offset; }
std::string_view SExpr::source() const {
  const SNode& n = tree_->node(index_);
  if (index_ == 0) return tree_->input();
  return tree_->input().substr(n.offset, n.end_offset - n.offset);
}
std::size_t SExpr::size() const { return tree_->node(index_).child_count; }
SExpr SExpr::first() const {
  if (!valid()) return {};
  const std::uint32_t c = tree_->node(index_).first_child;
  return c == 0 ? SExpr{} : SExpr(tree_, c);
}
SExpr SExpr::next() const {
  if (!valid()) return {};
  const std::uint32_t s = tree_->node(index_).next_sibling;
  return s == 0 ? SExpr{} : SExpr(tree_, s);
}
SExpr SExpr::operator[](std::size_t i) const {
  if (!valid()) return {};
  std::uint32_t c = tree_->node(index_).first_child;
  while (c != 0 && i > 0) {
    c = tree_->node(c).next_sibling;
    --i;
  }
  return c == 0 ? SExpr{} : SExpr(tree_, c);
}
std::optional<double> SExpr::as_double() const {
  if (!valid() || !is_atom()) return std::nullopt;
  return parse_double(text());
}
std::optional<long long> SExpr::as_int() const {
  if (!valid() || !is_atom()) return std::nullopt;
  return parse_int(text());
}
std::string_view SExpr::head() const {
  if (!valid() || !is_list()) return {};
  SExpr f = first();
  return f.valid() && f.is_atom() ? f.text() : std::string_view{};
}
SExpr::iterator& SExpr::iterator::operator++() {
  index_ = tree_->node(index_).next_sibling;
  return *this;
}
SExpr::iterator SExpr::begin() const {
  return iterator(tree_, valid() ? tree_->node(index_).first_child : 0);
}

Expected<void> SExprTree::parse(std::string_view text) {
  Lexer lex(text);
  input_ = lex.input();
  nodes_.clear();
  stack_.clear();
  last_.clear();
  nodes_.reserve(input_.size() / 4 + 4);
  nodes_.push_back(SNode{NodeKind::List, 0, 0, 0, 0, static_cast<std::uint32_t>(input_.size()), {}});
  stack_.push_back(0);
  last_.push_back(0);

  auto append = [this](SNode n) {
    const auto idx = static_cast<std::uint32_t>(nodes_.size());
    nodes_.push_back(n);
    const std::uint32_t parent = stack_.back();
    if (last_.back() == 0) {
      nodes_[parent].first_child = idx;
    } else {
      nodes_[last_.back()].next_sibling = idx;
    }
    last_.back() = idx;
    ++nodes_[parent].child_count;
    return idx;
  };

  for (;;) {
    const Token t = lex.next();
    switch (t.kind) {
      case TokenKind::End:
        if (stack_.size() > 1) {
          return unexpected("unbalanced: " + std::to_string(stack_.size() - 1) +
                            " '(' not closed at end (first open at offset " +
                            std::to_string(nodes_[stack_[1]].offset) + ")");
        }
        return {};
      case TokenKind::Error: return unexpected("unterminated string at offset " + std::to_string(t.offset));
      case TokenKind::Open: {
        if (static_cast<int>(stack_.size()) > kMaxDepth) {
          return unexpected("nesting deeper than " + std::to_string(kMaxDepth) + " at offset " +
                            std::to_string(t.offset));
        }
        const std::uint32_t idx = append(SNode{NodeKind::List, t.offset, 0, 0, 0, 0, {}});
        stack_.push_back(idx);
        last_.push_back(0);
        break;
      }
      case TokenKind::Close:
        if (stack_.size() <= 1) return unexpected("unexpected ')' at offset " + std::to_string(t.offset));
        nodes_[stack_.back()].end_offset = t.offset + 1;
        stack_.pop_back();
        last_.pop_back();
        break;
      case TokenKind::Atom:
        append(SNode{NodeKind::Atom, t.offset, 0, 0, 0, static_cast<std::uint32_t>(t.offset + t.text.size()),
                     t.text});
        break;
      case TokenKind::String:
        append(SNode{NodeKind::String, t.offset, 0, 0, 0,
                     static_cast<std::uint32_t>(t.offset + t.text.size() + 2), t.text});
        break;
    }
  }
}

Expected<SExprTree> parse_sexpr(std::string_view text) {
  SExprTree tree;
  if (auto r = tree.parse(text); !r) return unexpected(r.error());
  return tree;
}

// ---- numbers (the slow paths of the inline parse_double / parse_int) ----

std::optional<double> detail::parse_double_slow(std::string_view s) {
  if (s.empty()) return std::nullopt;
  // from_chars does not accept a leading '+'; rcssserver never writes one but strtod would accept it.
  std::string_view body = s;
  if (body[0] == '+') {
    body.remove_prefix(1);
    if (body.empty() || body[0] == '-') return std::nullopt;
  }
  // rcssserver's number grammar refuses a trailing '.' ("(turn 5.)") and words such as nan/inf
  // (golden/errors E1 .060/.063); from_chars would take them.
  if (body.back() == '.') return std::nullopt;
  double v = 0.0;
  auto [ptr, ec] = std::from_chars(body.data(), body.data() + body.size(), v);
  if (ec != std::errc() || ptr != body.data() + body.size() || !std::isfinite(v)) return std::nullopt;
  return v;
}

std::optional<long long> detail::parse_int_slow(std::string_view s) {
  if (s.empty()) return std::nullopt;
  if (s[0] == '+') {
    s.remove_prefix(1);
    if (s.empty() || s[0] == '-') return std::nullopt;
  }
  long long v = 0;
  auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec != std::errc() || ptr != s.data() + s.size()) return std::nullopt;
  return v;
}

}  // namespace unison::protocol

namespace unison::protocol::detail {

bool is_plain_atom(std::string_view s) {
  if (s.empty()) return false;
  for (char c : s) {
    if (c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\f' || c == '\v' || c == '(' || c == ')' ||
        c == '"' || c == '\0') {
      return false;
    }
  }
  return true;
}

}  // namespace unison::protocol::detail
