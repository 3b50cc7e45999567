#include "unison/protocol/server_messages.hpp"

#include <cstring>
#include <type_traits>

#include "parse_util.hpp"

namespace unison::protocol {

using detail::append_quoted;
using detail::append_str;
using detail::end_of;
using detail::expected_at;
using detail::num;

namespace {

// ---------------------------------------------------------------- small shared pieces

Expected<SExpr> single_root(const SExprTree& tree) {
  if (tree.size() == 0) return unexpected("empty message");
  if (tree.size() > 1) {
    SExpr second = tree[1];
    return unexpected("unexpected data after the message at offset " + std::to_string(second.offset()));
  }
  SExpr root = tree[0];
  if (!root.is_list()) return expected_at(root, "'('");
  if (root.head().empty()) return expected_at(root.first(), "a message name", root.offset() + 1);
  return root;
}

std::optional<Card> parse_card_word(std::string_view s) {
  if (s == "none") return Card::None;
  if (s == "yellow") return Card::Yellow;
  if (s == "red") return Card::Red;
  return std::nullopt;
}
std::string_view card_word(Card c) { return c == Card::Yellow ? "yellow" : c == Card::Red ? "red" : "none"; }

// ---------------------------------------------------------------- token reader
//
// The per-cycle messages (see, see_global / ok look, sense_body) are parsed straight from the
// lexer's tokens: no SExprTree is built, so a datagram costs one pass over its bytes, with no node
// vector and no child-list walks. Within that pass the hot tokens take shortcuts that skip
// building a Token: brackets (TokenReader::open/close) and short decimal numbers, scanned and
// converted at once (Lexer::next_short_number). Objects are built in place in the result vector,
// the readers return bool with the error kept in the TokenReader, and a flag id is assigned as one
// slice of the input. Together this cuts a typical see from ~125k to ~43k instructions.
//
// These are the only parsers of those messages, and they mirror the tree walk of the others: the
// same texts are accepted, the same fields filled, and errors are worded by detail::expected_at
// (a ')' is the "end of list" at the enclosing list's end). A tree parse checks a text's structure
// before its content; to keep that order of errors, a failing parse asks structural_error() (a
// tree parse of the text, run on the error path only) whether the text is malformed as a whole
// and reports that first.

class TokenReader {
 public:
  explicit TokenReader(std::string_view text) : lex_(text) {}
  /// Reads a node of an SExprTree built over the same input (object names of hear/clang, the
  /// (arm ...) of a fullstate) with the token parsers below.
  TokenReader(std::string_view input, std::uint32_t offset) : lex_(input) { lex_.seek(offset); }

  Token next() { return lex_.next(); }
  /// Shortcuts of next() for the brackets, the most frequent tokens: consume a '(' (giving its
  /// token, for errors) or a ')' when it comes next.
  bool open(Token& t) {
    std::uint32_t at = 0;
    if (!lex_.next_bracket('(', at)) return false;
    t = Token{TokenKind::Open, lex_.input().substr(at, 1), at};
    return true;
  }
  bool close() {
    std::uint32_t at = 0;
    return lex_.next_bracket(')', at);
  }
  /// Shortcut for the rest of a flag/goal/line name as rcssserver writes it: ")" or " c t)", atoms
  /// separated by single spaces. Then `slice` is those atoms as they stand (= joined by one space),
  /// the ')' is consumed and true returned; any other text consumes nothing and returns false.
  bool name_parts(std::string_view& slice) {
    const std::string_view in = lex_.input();
    const std::uint32_t p = lex_.position();
    const auto n = static_cast<std::uint32_t>(in.size());
    if (p < n && in[p] == ')') {
      slice = {};
      lex_.seek(p + 1);
      return true;
    }
    if (p >= n || in[p] != ' ') return false;
    const std::uint32_t begin = p + 1;
    for (std::uint32_t q = begin; q < n; ++q) {
      const char c = in[q];
      if (!detail::has_class(c, detail::kDelim)) continue;      // an atom byte
      if (c == ' ' && q > begin && in[q - 1] != ' ') continue;  // a single separating space
      if (c != ')' || q == begin || in[q - 1] == ' ') return false;
      slice = in.substr(begin, q - begin);
      lex_.seek(q + 1);
      return true;
    }
    return false;
  }
  /// The lexer's one-pass shortcut for a short number token (see Lexer::next_short_number).
  bool short_number(double& v) { return lex_.next_short_number(v); }
  bool short_number(int& v) { return lex_.next_short_int(v); }
  [[nodiscard]] std::string_view input() const { return lex_.input(); }
  /// Records "expected <what>" at token t; returns false, so that `return r.fail(t, "...")`
  /// ends the parse. The parsers stop at the first failure, so only one error is ever recorded.
  bool fail(const Token& t, std::string_view what) {
    error_ = detail::expected_at(lex_.input(), t, what);
    return false;
  }
  /// A structural error (unbalanced, unterminated string, ...): structural_error() words it.
  bool malformed() {
    error_ = unexpected("malformed message");
    return false;
  }
  Unexpected take_error() { return std::move(error_); }
  /// Consumes the rest of the current list, including its ')' (arguments the format ignores).
  bool skip_rest() {
    for (int depth = 1;;) {
      const Token t = next();
      if (t.kind == TokenKind::Open) {
        ++depth;
      } else if (t.kind == TokenKind::Close) {
        if (--depth == 0) return true;
      } else if (t.kind == TokenKind::End || t.kind == TokenKind::Error) {
        return malformed();
      }
    }
  }

 private:
  Lexer lex_;
  Unexpected error_{};
};

/// The text of an atom or a string token; "" for brackets (as SExpr::text() of a list).
std::string_view node_text(const Token& t) {
  return t.kind == TokenKind::Atom || t.kind == TokenKind::String ? t.text : std::string_view{};
}
/// `s == lit` for a string literal: a size check and a fixed-length memcmp, which the compiler
/// turns into one or two word compares (std::string_view's operator== is an out-of-line call).
template <std::size_t N>
bool eq(std::string_view s, const char (&lit)[N]) {
  return s.size() == N - 1 && std::memcmp(s.data(), lit, N - 1) == 0;
}
template <std::size_t N>
bool is_atom(const Token& t, const char (&lit)[N]) {
  return t.kind == TokenKind::Atom && eq(t.text, lit);
}
bool is_atom(const Token& t, std::string_view s) { return t.kind == TokenKind::Atom && t.text == s; }

// The readers return false on failure, with the error recorded in the TokenReader (cheaper than
// an bool per call on the hot path).
#define UNISON_TRY(expr)       \
  do {                         \
    if (!(expr)) return false; \
  } while (false)

/// Reads a number token into `out`, else "expected <what>".
template <typename T>
bool read_num(TokenReader& r, T& out, std::string_view what) {
  if (r.short_number(out)) return true;
  const Token t = r.next();
  if (!detail::num(t, out)) return r.fail(t, what);
  return true;
}
template <typename T>
bool read_num(TokenReader& r, std::optional<T>& out, std::string_view what) {
  T v{};
  UNISON_TRY(read_num(r, v, what));
  out = v;
  return true;
}

/// The structural error the tree parse reports for `text` (unbalanced, unterminated string, more
/// than one message, not a list, no name, head other than `head` when given), else `semantic`.
Unexpected structural_error(std::string_view text, std::string_view head, Unexpected semantic) {
  SExprTree tree;
  if (auto r = tree.parse(text); !r) return unexpected(r.error());
  auto root = single_root(tree);
  if (!root) return unexpected(root.error());
  if (!head.empty() && root->head() != head) return expected_at(root->first(), "'" + std::string(head) + "'");
  return semantic;
}

/// Reads a whole message `(h0 [h1] ...)`: checks its head words, runs `body` on what follows and
/// checks that nothing follows the message. Errors as described above.
template <typename T, typename Body>
Expected<T> read_message(std::string_view text, std::string_view h0, std::string_view h1, Body body) {
  TokenReader r(text);
  T m{};
  const bool ok = [&]() -> bool {
    if (r.next().kind != TokenKind::Open || !is_atom(r.next(), h0)) return r.malformed();
    if (!h1.empty() && !is_atom(r.next(), h1)) return r.malformed();
    UNISON_TRY(body(r, m));  // consumes the message's ')'
    if (r.next().kind != TokenKind::End) return r.malformed();
    return true;
  }();
  if (!ok) return structural_error(text, h0, r.take_error());
  return m;
}

// ---------------------------------------------------------------- object names and tails

// (f c t) (g r) (l b) (b) (p "T" 3 goalie) (F) (G) (B) (P). `first` is the name's '(' (anything
// else is an error); reads up to and including the name's ')'.
bool read_object_name(TokenReader& r, const Token& first, ObjectName& n) {
  if (first.kind != TokenKind::Open) return r.fail(first, "an object name like (f c)");
  const Token h = r.next();
  if (h.kind != TokenKind::Atom) return r.fail(first, "an object name like (f c)");
  if (h.text.size() != 1) return r.fail(h, "object kind f, g, l, b or p");
  switch (h.text[0]) {
    case 'f': n.kind = ObjectKind::Flag; break;
    case 'g': n.kind = ObjectKind::Goal; break;
    case 'l': n.kind = ObjectKind::Line; break;
    case 'b': n.kind = ObjectKind::Ball; break;
    case 'p': n.kind = ObjectKind::Player; break;
    case 'F': n.kind = ObjectKind::Flag, n.out_of_view = true; break;
    case 'G': n.kind = ObjectKind::Goal, n.out_of_view = true; break;
    case 'B': n.kind = ObjectKind::Ball, n.out_of_view = true; break;
    case 'P': n.kind = ObjectKind::Player, n.out_of_view = true; break;
    default: return r.fail(h, "object kind f, g, l, b or p");
  }
  if (n.kind == ObjectKind::Player) {
    Token c = r.next();
    if (c.kind == TokenKind::String) {
      n.team = std::string(c.text);
      c = r.next();
      if (c.kind != TokenKind::Close) {
        int u = 0;
        if (!detail::num(c, u)) return r.fail(c, "a uniform number");
        n.unum = u;
        c = r.next();
        if (c.kind != TokenKind::Close) {
          if (!is_atom(c, "goalie")) return r.fail(c, "'goalie'");
          n.goalie = true;
          c = r.next();
        }
      }
    }
    if (c.kind != TokenKind::Close) return r.fail(c, "')' after the player name");
    return true;
  }
  // The id is the name's atoms joined by one space ("t l 10"). rcssserver separates them by one
  // space, so the id is usually one slice of the input, assigned at once (it fits std::string's
  // inline buffer: no allocation); other spacing is rebuilt atom by atom.
  if (std::string_view parts; r.name_parts(parts)) {
    n.id.assign(parts);
    return true;
  }
  for (Token c = r.next(); c.kind != TokenKind::Close; c = r.next()) {  // other spacing
    if (c.kind != TokenKind::Atom) return r.fail(c, "a flag name part");
    if (!n.id.empty()) n.id += ' ';
    n.id.append(c.text);
  }
  return true;
}

/// An object name held by an SExprTree over `input` (hear, clang), read by the same parser.
Expected<ObjectName> parse_object_name(std::string_view input, const SExpr& e) {
  TokenReader r(input, e.offset());
  ObjectName n;
  if (!read_object_name(r, r.next(), n)) return r.take_error();
  return n;
}

// The numbers after an object's name (at most 8), then its markers.
struct ObjectTail {
  double vals[8] = {};
  int count = 0;
  bool t = false, k = false, f = false;
  Card card = Card::None;
};
// Reads an object's tail up to and including the object's ')'.
bool read_object_tail(TokenReader& r, int max_numbers, ObjectTail& tail) {
  while (tail.count < max_numbers && r.short_number(tail.vals[tail.count])) ++tail.count;
  if (r.close()) return true;  // no markers: the common case
  Token c = r.next();
  for (; c.kind != TokenKind::Close; c = r.next()) {
    double v = 0.0;
    if (!detail::num(c, v)) break;
    if (tail.count >= max_numbers) return r.fail(c, "')' (too many numbers)");
    tail.vals[tail.count++] = v;
  }
  for (; c.kind != TokenKind::Close; c = r.next()) {
    const char m = c.kind == TokenKind::Atom && c.text.size() == 1 ? c.text[0] : '\0';
    switch (m) {
      case 't': tail.t = true; break;
      case 'k': tail.k = true; break;
      case 'f': tail.f = true; break;
      case 'y': tail.card = Card::Yellow; break;
      case 'r': tail.card = Card::Red; break;
      default: return r.fail(c, "a number or a marker t, k, f, y or r");
    }
  }
  return true;
}

/// One `((name) numbers markers)` of an object list: `open` is its '('; fills name and tail.
bool read_object(TokenReader& r, const Token& open, std::string_view what, ObjectName& name,
                 ObjectTail& tail) {
  if (open.kind != TokenKind::Open) return r.fail(open, what);
  Token first;
  if (!r.open(first)) {
    first = r.next();
    if (first.kind == TokenKind::Close) return r.fail(open, what);  // "()"
  }
  UNISON_TRY(read_object_name(r, first, name));
  return read_object_tail(r, 7, tail);
}

void append_object_name(std::string& out, const ObjectName& n) {
  static constexpr char kLower[] = {'f', 'g', 'l', 'b', 'p'};
  static constexpr char kUpper[] = {'F', 'G', 'L', 'B', 'P'};
  const auto k = static_cast<std::size_t>(n.kind);
  const char head[3] = {'(', n.out_of_view ? kUpper[k] : kLower[k], ' '};
  if (n.kind == ObjectKind::Player) {
    out.append(head, n.team ? 3 : 2);
    if (n.team) {
      append_quoted(out, *n.team);
      if (n.unum) {
        out += ' ';
        append_int(out, *n.unum);
        if (n.goalie) out += " goalie";
      }
    }
  } else {
    out.append(head, n.id.empty() ? 2 : 3);  // "(f " then the id, or "(b"
    append_str(out, n.id);
  }
  out += ')';
}

/// ' ' and a number, as one append.
void sp(std::string& out, double v) {
  char buf[detail::kMaxNumberChars + 1];
  buf[0] = ' ';
  out.append(buf, detail::write_number(buf + 1, v));
}

// ---------------------------------------------------------------- see

// After "(see": "0 ((f c) 49.4 48) ((f c t) 33.1 5 0 0) ((b) 3.3 12 0 0) ((p "HELIOS_B" 3) 10.2 -5 0 0
// 180 170 k) ((l r) 36.1 -86))"
bool read_see(TokenReader& r, See& s) {
  UNISON_TRY(read_num(r, s.time, "the time"));
  // About one object per 16 bytes ("((f c) 49.4 48) "): one allocation for a whole view.
  s.objects.reserve(r.input().size() / 16 + 1);
  for (;;) {
    Token c;
    if (!r.open(c) && (c = r.next()).kind == TokenKind::Close) break;  // else read_object rejects c
    SeenObject& o = s.objects.emplace_back();                          // filled in place: no SeenObject moves
    ObjectTail tail;
    UNISON_TRY(read_object(r, c, "an object like ((f c) 10 20)", o.name, tail));
    const double* v = tail.vals;
    switch (tail.count) {
      case 1: o.dir = v[0]; break;
      case 2: o.dist = v[0], o.dir = v[1]; break;
      case 3: o.dist = v[0], o.dir = v[1], o.point_dir = v[2]; break;
      case 4: o.dist = v[0], o.dir = v[1], o.dist_chg = v[2], o.dir_chg = v[3]; break;
      case 6:
      case 7:
        o.dist = v[0], o.dir = v[1], o.dist_chg = v[2], o.dir_chg = v[3], o.body = v[4], o.head = v[5];
        if (tail.count == 7) o.point_dir = v[6];
        break;
      default: return r.fail(c, "1, 2, 3, 4, 6 or 7 numbers after the object name");
    }
    if (tail.f || tail.card != Card::None) return r.fail(c, "markers t or k only in a see");
    o.tackle = tail.t;
    o.kick = tail.k;
  }
  return true;
}

// ---------------------------------------------------------------- see_global / ok look

// After "(see_global" or "(ok look": "0 ((g r) 52.5 0) ((b) 0 0 0 0) ((p "HELIOS_A" 1 goalie) -49 0 0 0 8
// 0))"
bool read_see_global(TokenReader& r, SeeGlobal& g) {
  UNISON_TRY(read_num(r, g.time, "the time"));
  for (Token c = r.next(); c.kind != TokenKind::Close; c = r.next()) {
    GlobalObject& o = g.objects.emplace_back();
    ObjectTail tail;
    UNISON_TRY(read_object(r, c, "an object like ((b) 0 0 0 0)", o.name, tail));
    const double* v = tail.vals;
    const int n = tail.count;
    if (n != 2 && n != 4 && n != 6 && n != 7) return r.fail(c, "2, 4, 6 or 7 numbers after the object name");
    o.x = v[0];
    o.y = v[1];
    if (n >= 4) o.vx = v[2], o.vy = v[3];
    if (n >= 6) o.body = v[4], o.neck = v[5];
    if (n == 7) o.point_dir = v[6];
    o.tackle = tail.t;
    o.kick = tail.k;
    o.foul = tail.f;
    o.card = tail.card;
  }
  return true;
}

void append_see_global(std::string& out, const SeeGlobal& g) {
  out += g.look ? "(ok look " : "(see_global ";
  append_int(out, g.time);
  for (const GlobalObject& o : g.objects) {
    out += " (";
    append_object_name(out, o.name);
    sp(out, o.x);
    sp(out, o.y);
    if (o.vx) sp(out, *o.vx), sp(out, o.vy.value_or(0.0));
    if (o.body) sp(out, *o.body), sp(out, o.neck.value_or(0.0));
    if (o.point_dir) sp(out, *o.point_dir);
    if (o.tackle) out += " t";
    if (o.kick) out += " k";
    if (o.foul) out += " f";
    if (o.card == Card::Red) out += " r";
    if (o.card == Card::Yellow) out += " y";
    out += ')';
  }
  out += ')';
}

// ---------------------------------------------------------------- tree arguments (fullstate)

Expected<int> int_arg(const SExpr& list, std::size_t i) {
  int v = 0;
  SExpr a = list[i];
  if (!num(a, v)) return expected_at(a, "an integer", end_of(list));
  return v;
}
Expected<double> dbl_arg(const SExpr& list, std::size_t i) {
  double v = 0;
  SExpr a = list[i];
  if (!num(a, v)) return expected_at(a, "a number", end_of(list));
  return v;
}

#define UNISON_TRY_ASSIGN(lhs, expr)                          \
  do {                                                        \
    auto unison_tmp_ = (expr);                                \
    if (!unison_tmp_) return unexpected(unison_tmp_.error()); \
    lhs = *unison_tmp_;                                       \
  } while (false)

void append_arm(std::string& out, const ArmState& a) {
  out += " (arm (movable ";
  append_int(out, a.movable);
  out += ") (expires ";
  append_int(out, a.expires);
  out += ") (target ";
  append_number(out, a.target_dist);
  out += ' ';
  append_number(out, a.target_dir);
  out += ") (count ";
  append_int(out, a.count);
  out += "))";
}

// ---------------------------------------------------------------- sense_body
//
// Each section is `(name args...)`; like the tree walk, a section reads the arguments it knows and
// ignores any further ones (skip_rest), except the one-number counters, which must end there.

/// After "(arm": "(movable 0) (expires 0) (target 0 0) (count 0))", up to and including the ')'.
bool read_arm(TokenReader& r, ArmState& a) {
  for (Token c = r.next(); c.kind != TokenKind::Close; c = r.next()) {
    constexpr std::string_view kWhat = "(movable|expires|target|count ...)";
    if (c.kind != TokenKind::Open) return r.fail(c, kWhat);
    const Token h = r.next();
    if (is_atom(h, "movable")) {
      UNISON_TRY(read_num(r, a.movable, "an integer"));
    } else if (is_atom(h, "expires")) {
      UNISON_TRY(read_num(r, a.expires, "an integer"));
    } else if (is_atom(h, "target")) {
      UNISON_TRY(read_num(r, a.target_dist, "a number"));
      UNISON_TRY(read_num(r, a.target_dir, "a number"));
    } else if (is_atom(h, "count")) {
      UNISON_TRY(read_num(r, a.count, "an integer"));
    } else {
      return r.fail(c, kWhat);
    }
    UNISON_TRY(r.skip_rest());
  }
  return true;
}

/// An (arm ...) held by an SExprTree over `input` (fullstate), read by the same parser.
Expected<ArmState> parse_arm(std::string_view input, const SExpr& e) {
  TokenReader r(input, e.offset());
  r.next();  // '('
  r.next();  // arm
  ArmState a;
  if (!read_arm(r, a)) return r.take_error();
  return a;
}

/// After "(focus": "(target none) (count 0))" | "(target l 7) (count 3))".
bool read_focus(TokenReader& r, SenseBody& b) {
  const Token t = r.next();
  if (t.kind != TokenKind::Open || !is_atom(r.next(), "target")) return r.fail(t, "(target ...)");
  const Token who = r.next();
  if (is_atom(who, "none")) {
    b.focus_target.reset();
  } else {
    const std::string_view w = node_text(who);
    const std::optional<Side> s = w.size() == 1 ? side_from_char(w[0]) : std::nullopt;
    if (!s || *s == Side::Neutral) return r.fail(who, "none, l or r");
    int u = 0;
    UNISON_TRY(read_num(r, u, "a uniform number"));
    b.focus_target = PlayerId{*s, u};
  }
  UNISON_TRY(r.skip_rest());  // the target's ')'
  const Token n = r.next();
  if (n.kind != TokenKind::Open || !is_atom(r.next(), "count")) return r.fail(n, "(count N)");
  UNISON_TRY(read_num(r, b.focus_count, "an integer"));
  UNISON_TRY(r.skip_rest());  // the count's ')'
  return r.skip_rest();       // the focus section's ')'
}

/// After "(sense_body": "0 (view_mode high normal) (stamina 8000 1 130600) ... (focus_point 0 0))".
bool read_sense_body(TokenReader& r, SenseBody& b) {
  UNISON_TRY(read_num(r, b.time, "the time"));
  for (Token c = r.next(); c.kind != TokenKind::Close; c = r.next()) {
    if (c.kind != TokenKind::Open) return r.fail(c, "a (name ...) section");
    const Token ht = r.next();
    const std::string_view h = ht.kind == TokenKind::Atom ? ht.text : std::string_view{};
    // The one-number count sections (a switch on the length, then fixed-size compares).
    int* counter = nullptr;
    switch (h.size()) {
      case 3: counter = eq(h, "say") ? &b.say : nullptr; break;
      case 4:
        counter = eq(h, "kick")   ? &b.kick
                  : eq(h, "dash") ? &b.dash
                  : eq(h, "turn") ? &b.turn
                  : eq(h, "move") ? &b.move
                                  : nullptr;
        break;
      case 5: counter = eq(h, "catch") ? &b.catch_count : nullptr; break;
      case 9: counter = eq(h, "turn_neck") ? &b.turn_neck : nullptr; break;
      case 11: counter = eq(h, "change_view") ? &b.change_view : nullptr; break;
      default: break;
    }
    if (counter != nullptr) {
      UNISON_TRY(read_num(r, *counter, "an integer"));
      const Token e = r.next();
      if (e.kind != TokenKind::Close) return r.fail(e, "')'");
      continue;
    }
    if (eq(h, "change_focus")) {
      UNISON_TRY(read_num(r, b.change_focus, "an integer"));
    } else if (eq(h, "view_mode")) {
      const Token qt = r.next();
      auto q = parse_view_quality(node_text(qt));
      if (!q) return r.fail(qt, "high or low");
      const Token wt = r.next();
      auto w = parse_view_width(node_text(wt));
      if (!w) return r.fail(wt, "narrow, normal or wide");
      b.view_quality = *q;
      b.view_width = *w;
    } else if (eq(h, "stamina")) {
      UNISON_TRY(read_num(r, b.stamina, "a number"));
      UNISON_TRY(read_num(r, b.effort, "a number"));
      const Token cap = r.next();
      if (cap.kind == TokenKind::Close) continue;  // before v13: no capacity
      double v = 0.0;
      if (!detail::num(cap, v)) return r.fail(cap, "a number");
      b.stamina_capacity = v;
    } else if (eq(h, "speed")) {
      UNISON_TRY(read_num(r, b.speed, "a number"));
      UNISON_TRY(read_num(r, b.speed_dir, "a number"));
    } else if (eq(h, "head_angle")) {
      UNISON_TRY(read_num(r, b.head_angle, "a number"));
    } else if (eq(h, "arm")) {
      UNISON_TRY(read_arm(r, b.arm));
      continue;  // read_arm consumed the ')'
    } else if (eq(h, "focus")) {
      UNISON_TRY(read_focus(r, b));
      continue;
    } else if (eq(h, "tackle") || eq(h, "collision") || eq(h, "foul")) {
      // (tackle (expires N) (count N)) | (collision none) | (collision (ball) (player) (post)) |
      // (foul (charged N) (card none|yellow|red))
      for (Token t = r.next(); t.kind != TokenKind::Close; t = r.next()) {
        if (eq(h, "collision") && is_atom(t, "none")) continue;
        const std::string_view what = eq(h, "tackle")      ? "(expires N) or (count N)"
                                      : eq(h, "collision") ? "none, (ball), (player) or (post)"
                                                           : "(charged N) or (card C)";
        if (t.kind != TokenKind::Open) return r.fail(t, what);
        const Token w = r.next();
        if (eq(h, "tackle") && is_atom(w, "expires")) {
          UNISON_TRY(read_num(r, b.tackle_expires, "an integer"));
        } else if (eq(h, "tackle") && is_atom(w, "count")) {
          UNISON_TRY(read_num(r, b.tackle_count, "an integer"));
        } else if (eq(h, "collision") && is_atom(w, "ball")) {
          b.collision_ball = true;
        } else if (eq(h, "collision") && is_atom(w, "player")) {
          b.collision_player = true;
        } else if (eq(h, "collision") && is_atom(w, "post")) {
          b.collision_post = true;
        } else if (eq(h, "foul") && is_atom(w, "charged")) {
          UNISON_TRY(read_num(r, b.foul_charged, "an integer"));
        } else if (eq(h, "foul") && is_atom(w, "card")) {
          const Token ct = r.next();
          auto cd = parse_card_word(node_text(ct));
          if (!cd) return r.fail(ct, "none, yellow or red");
          b.card = *cd;
        } else {
          return r.fail(t, what);
        }
        UNISON_TRY(r.skip_rest());
      }
      if (eq(h, "foul") && !b.foul_charged) b.foul_charged = 0;
      continue;  // the loop consumed the section's ')'
    } else if (eq(h, "focus_point")) {
      UNISON_TRY(read_num(r, b.focus_point_dist, "a number"));
      UNISON_TRY(read_num(r, b.focus_point_dir, "a number"));
    } else {
      return r.fail(c, "a sense_body section");
    }
    UNISON_TRY(r.skip_rest());  // arguments after the known ones are ignored, as rcssserver clients do
  }
  return true;
}

// ---------------------------------------------------------------- fullstate

Expected<Fullstate> parse_fullstate_root(std::string_view input, const SExpr& root) {
  Fullstate f;
  SExpr c = root.first().next();
  if (!num(c, f.time)) return expected_at(c, "the time", end_of(root));
  // rcssserver always writes these six sections; a fullstate without one is malformed.
  bool has_pmode = false, has_vmode = false, has_count = false, has_arm = false, has_score = false,
       has_ball = false;
  for (c = c.next(); c.valid(); c = c.next()) {
    if (!c.is_list() || c.empty()) return expected_at(c, "a fullstate section");
    const std::string_view h = c.head();
    if (h == "pmode") {
      has_pmode = true;
      if (!c[1].valid() || !c[1].is_atom()) return expected_at(c[1], "a play mode", end_of(c));
      f.play_mode = std::string(c[1].text());
    } else if (h == "vmode") {
      has_vmode = true;
      auto q = parse_view_quality(c[1].valid() ? c[1].text() : "");
      auto w = parse_view_width(c[2].valid() ? c[2].text() : "");
      if (!q) return expected_at(c[1], "high or low", end_of(c));
      if (!w) return expected_at(c[2], "narrow, normal or wide", end_of(c));
      f.view_quality = *q;
      f.view_width = *w;
    } else if (h == "count") {
      has_count = true;
      f.counts.clear();
      for (SExpr n = c[1]; n.valid(); n = n.next()) {
        int v = 0;
        if (!num(n, v)) return expected_at(n, "an integer count");
        f.counts.push_back(v);
      }
    } else if (h == "arm") {
      has_arm = true;
      UNISON_TRY_ASSIGN(f.arm, parse_arm(input, c));
    } else if (h == "score") {
      has_score = true;
      UNISON_TRY_ASSIGN(f.score_left, int_arg(c, 1));
      UNISON_TRY_ASSIGN(f.score_right, int_arg(c, 2));
    } else if (c.first().is_list() && c.first().head() == "b") {
      has_ball = true;
      UNISON_TRY_ASSIGN(f.ball_x, dbl_arg(c, 1));
      UNISON_TRY_ASSIGN(f.ball_y, dbl_arg(c, 2));
      UNISON_TRY_ASSIGN(f.ball_vx, dbl_arg(c, 3));
      UNISON_TRY_ASSIGN(f.ball_vy, dbl_arg(c, 4));
      if (c.size() != 5) return expected_at(c[5], "')'");
    } else if (c.first().is_list() && c.first().head() == "p") {
      // ((p l 1 g 0) x y vx vy body neck [pdist pdir] [t|k|f] [r|y] [(focus_point d a)] (stamina s e r c))
      FullstatePlayer p;
      SExpr n = c.first();
      SExpr a = n[1];
      std::optional<Side> s = a.valid() && a.text().size() == 1 ? side_from_char(a.text()[0]) : std::nullopt;
      if (!s || *s == Side::Neutral) return expected_at(a, "l or r", end_of(n));
      p.side = *s;
      if (!num(n[2], p.unum)) return expected_at(n[2], "a uniform number", end_of(n));
      SExpr t = n[3];
      if (t.is("g")) {
        p.goalie = true;
        t = t.next();
      }
      if (!num(t, p.type)) return expected_at(t, "a player type", end_of(n));
      if (t.next().valid()) return expected_at(t.next(), "')'");
      double v[8];
      int cnt = 0;
      SExpr x = n.next();
      for (; x.valid() && cnt < 8 && num(x, v[cnt]); x = x.next()) ++cnt;
      if (cnt != 6 && cnt != 8) return expected_at(x, "6 or 8 numbers after the player name", end_of(c));
      p.x = v[0], p.y = v[1], p.vx = v[2], p.vy = v[3], p.body = v[4], p.neck = v[5];
      if (cnt == 8) p.point_dist = v[6], p.point_dir = v[7];
      // After the numbers: (focus_point D A) (v18), (stamina S E R C), then the markers
      // t|k|f (tackling, kicked, foul charged) and y|r (card), as rcssserver 19 writes them.
      bool stamina = false;
      for (; x.valid(); x = x.next()) {
        if (x.is_atom()) {
          const std::string_view m = x.text();
          if (m == "t")
            p.tackle = true;
          else if (m == "k")
            p.kick = true;
          else if (m == "f")
            p.foul = true;
          else if (m == "y")
            p.card = Card::Yellow;
          else if (m == "r")
            p.card = Card::Red;
          else
            return expected_at(x, "a marker t, k, f, y or r");
          continue;
        }
        const std::string_view sh = x.head();
        if (sh == "focus_point") {
          UNISON_TRY_ASSIGN(p.focus_dist, dbl_arg(x, 1));
          UNISON_TRY_ASSIGN(p.focus_dir, dbl_arg(x, 2));
        } else if (sh == "stamina") {
          UNISON_TRY_ASSIGN(p.stamina, dbl_arg(x, 1));
          UNISON_TRY_ASSIGN(p.effort, dbl_arg(x, 2));
          UNISON_TRY_ASSIGN(p.recovery, dbl_arg(x, 3));
          if (x.size() > 4) UNISON_TRY_ASSIGN(p.capacity, dbl_arg(x, 4));
          stamina = true;
        } else {
          return expected_at(x, "(focus_point ...), (stamina ...) or a marker");
        }
      }
      if (!stamina) return expected_at(x, "(stamina ...)", end_of(c));
      f.players.push_back(std::move(p));
    } else {
      return expected_at(c, "a fullstate section");
    }
  }
  const std::pair<bool, const char*> required[] = {{has_pmode, "(pmode ...)"}, {has_vmode, "(vmode ...)"},
                                                   {has_count, "(count ...)"}, {has_arm, "(arm ...)"},
                                                   {has_score, "(score ...)"}, {has_ball, "((b) ...)"}};
  for (const auto& [present, what] : required)
    if (!present) return expected_at(c, std::string(what) + " in the fullstate", end_of(root));
  return f;
}

void append_fullstate(std::string& out, const Fullstate& f) {
  out += "(fullstate ";
  append_int(out, f.time);
  out += " (pmode ";
  append_str(out, f.play_mode);
  out += ") (vmode ";
  append_str(out, view_quality_name(f.view_quality));
  out += ' ';
  append_str(out, view_width_name(f.view_width));
  out += ") (count";
  for (int n : f.counts) out += ' ', append_int(out, n);
  out += ')';
  append_arm(out, f.arm);
  out += " (score ";
  append_int(out, f.score_left);
  out += ' ';
  append_int(out, f.score_right);
  out += ") ((b)";
  sp(out, f.ball_x), sp(out, f.ball_y), sp(out, f.ball_vx), sp(out, f.ball_vy);
  out += ')';
  for (const FullstatePlayer& p : f.players) {
    out += " ((p ";
    out += side_char(p.side);
    out += ' ';
    append_int(out, p.unum);
    if (p.goalie) out += " g";
    out += ' ';
    append_int(out, p.type);
    out += ')';
    sp(out, p.x), sp(out, p.y), sp(out, p.vx), sp(out, p.vy), sp(out, p.body), sp(out, p.neck);
    if (p.point_dist) sp(out, *p.point_dist), sp(out, p.point_dir.value_or(0.0));
    if (p.focus_dist) {
      out += " (focus_point ";
      append_number(out, *p.focus_dist);
      sp(out, p.focus_dir.value_or(0.0));
      out += ')';
    }
    out += " (stamina ";
    append_number(out, p.stamina);
    sp(out, p.effort), sp(out, p.recovery);
    if (p.capacity) sp(out, *p.capacity);
    out += ')';
    if (p.tackle) out += " t";
    if (p.kick) out += " k";
    if (p.foul) out += " f";
    if (p.card == Card::Red) out += " r";
    if (p.card == Card::Yellow) out += " y";
    out += ')';
  }
  out += ')';
}

// ---------------------------------------------------------------- hear

Expected<Hear> parse_hear_root(std::string_view input, const SExpr& root) {
  Hear h;
  SExpr c = root.first().next();
  auto message_from = [&h](const SExpr& m) -> Expected<void> {
    if (!m.valid()) return {};
    if (m.is_string()) {
      h.message = std::string(m.text());
      h.quoted = true;
    } else {
      h.message = std::string(m.source().empty() ? m.text() : m.source());
      if (m.is_atom()) h.message = std::string(m.text());
      h.quoted = false;
    }
    if (m.next().valid()) return expected_at(m.next(), "')' after the message");
    return {};
  };
  if (c.is("referee")) {  // trainer: (hear referee 0 play_on)
    h.from = Hear::From::Referee;
    h.time_after_sender = true;
    if (!num(c.next(), h.time)) return expected_at(c.next(), "the time", end_of(root));
    if (!c.next().next().valid()) return expected_at({}, "a message", end_of(root));
    if (auto r = message_from(c.next().next()); !r) return unexpected(r.error());
    return h;
  }
  if (!num(c, h.time)) return expected_at(c, "the time", end_of(root));
  SExpr s = c.next();
  if (!s.valid()) return expected_at(s, "a sender", end_of(root));
  SExpr m = s.next();
  if (s.is_list()) {  // coach hearing a player: (p "Team" 1 goalie)
    auto name = parse_object_name(input, s);
    if (!name || name->kind != ObjectKind::Player || !name->team || !name->unum) {
      return expected_at(s, "(p \"Team\" Unum [goalie])");
    }
    h.from = Hear::From::ObservedPlayer;
    h.sender = *name->team;
    h.unum = name->unum;
    h.goalie = name->goalie;
  } else if (s.is_string()) {
    return expected_at(s, "a sender");
  } else if (s.is("referee")) {
    h.from = Hear::From::Referee;
  } else if (s.is("self")) {
    h.from = Hear::From::Self;
  } else if (s.is("our") || s.is("opp")) {  // short form: no direction, no message
    h.from = s.is("our") ? Hear::From::Teammate : Hear::From::Opponent;
    if (h.from == Hear::From::Teammate) {
      int u = 0;
      if (!num(m, u)) return expected_at(m, "a uniform number", end_of(root));
      h.unum = u;
      m = m.next();
    }
    if (m.valid()) return expected_at(m, "')'");
    return h;
  } else if (double d = 0; num(s, d)) {
    h.dir = d;
    h.from = Hear::From::Player;
    if (m.is("our")) {
      h.from = Hear::From::Teammate;
      int u = 0;
      if (!num(m.next(), u)) return expected_at(m.next(), "a uniform number", end_of(root));
      h.unum = u;
      m = m.next().next();
    } else if (m.is("opp")) {
      h.from = Hear::From::Opponent;
      m = m.next();
    }
  } else {
    h.from = Hear::From::Coach;
    h.sender = std::string(s.text());
  }
  if (!m.valid()) return expected_at(m, "a message", end_of(root));
  if (auto r = message_from(m); !r) return unexpected(r.error());
  return h;
}

void append_hear(std::string& out, const Hear& h) {
  out += "(hear ";
  auto msg = [&] {
    if (!h.message) return;
    out += ' ';
    if (h.quoted) {
      append_quoted(out, *h.message);
    } else {
      append_str(out, *h.message);
    }
  };
  if (h.time_after_sender) {
    out += "referee ";
    append_int(out, h.time);
    msg();
    out += ')';
    return;
  }
  append_int(out, h.time);
  switch (h.from) {
    case Hear::From::Referee: out += " referee"; break;
    case Hear::From::Self: out += " self"; break;
    case Hear::From::Coach: out += ' ', append_str(out, h.sender); break;
    case Hear::From::ObservedPlayer:
      out += " (p ";
      append_quoted(out, h.sender);
      out += ' ';
      append_int(out, h.unum.value_or(0));
      if (h.goalie) out += " goalie";
      out += ')';
      break;
    case Hear::From::Player:
    case Hear::From::Teammate:
    case Hear::From::Opponent:
      if (h.dir) sp(out, *h.dir);
      if (h.from == Hear::From::Teammate) out += " our ", append_int(out, h.unum.value_or(0));
      if (h.from == Hear::From::Opponent) out += " opp";
      break;
  }
  msg();
  out += ')';
}

// ---------------------------------------------------------------- params

template <typename T>
void append_value(std::string& out, const T& v) {
  if constexpr (std::is_same_v<T, bool>) {
    out += v ? '1' : '0';
  } else if constexpr (std::is_same_v<T, int>) {
    append_int(out, v);
  } else if constexpr (std::is_same_v<T, double>) {
    append_number(out, v);
  } else {
    append_quoted(out, v);
  }
}

template <typename T>
bool read_value(const SExpr& e, T& out) {
  if constexpr (std::is_same_v<T, bool>) {
    // rcssserver writes 0/1; config files and older servers may say true/false/on/off.
    if (!e.valid() || !e.is_atom()) return false;
    const std::string_view s = e.text();
    if (s == "1" || s == "true" || s == "on") return out = true, true;
    if (s == "0" || s == "false" || s == "off") return out = false, true;
    return false;
  } else if constexpr (std::is_same_v<T, std::string>) {
    if (!e.valid() || e.is_list()) return false;
    out = std::string(e.text());
    return true;
  } else {
    return num(e, out);
  }
}

// Parses (head (name value)(name value)...) into a params struct visited by for_each_versioned.
// Returns the highest min_version among the parameters present; every parameter up to that
// version must be present, so that serializing with that version reproduces the message.
template <typename P>
Expected<int> parse_param_list(const SExpr& root, P& params, int floor_version) {
  constexpr std::size_t kMax = 256;
  bool seen[kMax] = {};
  int max_version = floor_version;
  for (SExpr c = root.first().next(); c.valid(); c = c.next()) {
    if (!c.is_list() || c.size() != 2 || !c.first().is_atom()) return expected_at(c, "(name value)");
    const std::string_view name = c.first().text();
    bool found = false;
    bool ok = true;
    std::size_t i = 0;
    params.for_each_versioned([&](std::string_view n, auto& field, int ver) {
      if (!found && n == name) {
        found = true;
        seen[i] = true;
        ok = read_value(c[1], field);
        if (ver > max_version) max_version = ver;
      }
      ++i;
    });
    if (!found)
      return unexpected("unknown parameter '" + std::string(name) + "' at offset " +
                        std::to_string(c.offset()));
    if (!ok) return expected_at(c[1], "a value for " + std::string(name));
  }
  std::string missing;
  std::size_t i = 0;
  params.for_each_versioned([&](std::string_view n, auto&, int ver) {
    if (ver <= max_version && !seen[i] && missing.empty()) missing = std::string(n);
    ++i;
  });
  if (!missing.empty()) {
    return unexpected("parameter '" + missing + "' missing from (" + std::string(root.head()) +
                      " ...) at offset " + std::to_string(end_of(root)));
  }
  return max_version;
}

template <typename P>
std::string serialize_params(std::string_view head, const P& params, int version) {
  std::string out;
  out.reserve(4096);
  out += '(';
  append_str(out, head);
  out += ' ';
  params.for_each_versioned([&](std::string_view n, const auto& field, int ver) {
    if (ver > version) return;
    out += '(';
    append_str(out, n);
    out += ' ';
    append_value(out, field);
    out += ')';
  });
  out += ')';
  return out;
}

// ---------------------------------------------------------------- the rest

std::string rest_source(const SExpr& root, const SExpr& from) {
  if (!from.valid()) return {};
  const std::uint32_t b = from.offset();
  const std::uint32_t e = end_of(root);  // offset of the closing ')'
  std::string_view all = root.source();
  std::string_view r = all.substr(b - root.offset(), e - b);
  while (!r.empty() && (r.back() == ' ' || r.back() == '\t' || r.back() == '\n')) r.remove_suffix(1);
  return std::string(r);
}

// The messages parsed from a tree (all but the per-cycle ones, see parse_server_message).
Expected<ServerMessage> parse_root(std::string_view input, const SExpr& root) {
  const std::string_view h = root.head();
  SExpr a1 = root.first().next();
  if (h == "hear") {
    auto r = parse_hear_root(input, root);
    if (!r) return unexpected(r.error());
    return ServerMessage{std::move(*r)};
  }
  if (h == "think") {
    if (a1.valid()) return expected_at(a1, "')'");
    return ServerMessage{Think{}};
  }
  if (h == "fullstate") {
    auto r = parse_fullstate_root(input, root);
    if (!r) return unexpected(r.error());
    return ServerMessage{std::move(*r)};
  }
  if (h == "ok") {
    if (!a1.valid() || !a1.is_atom()) return expected_at(a1, "a command name", end_of(root));
    return ServerMessage{Ok{std::string(a1.text()), rest_source(root, a1.next())}};
  }
  if (h == "error" || h == "warning") {
    if (!a1.valid()) return expected_at(a1, "a reason", end_of(root));
    std::string text = rest_source(root, a1);
    if (h == "error") return ServerMessage{ErrorMsg{std::move(text)}};
    return ServerMessage{Warning{std::move(text)}};
  }
  if (h == "init") {
    // (init l 11 before_kick_off) | (init l ok) | (init ok)
    InitReply r;
    SExpr c = a1;
    if (c.valid() && c.is_atom() && c.text().size() == 1 && side_from_char(c.text()[0])) {
      r.side = side_from_char(c.text()[0]);
      c = c.next();
      int u = 0;
      if (num(c, u)) {
        r.unum = u;
        c = c.next();
      }
    }
    if (!c.valid() || !c.is_atom()) return expected_at(c, "a play mode or ok", end_of(root));
    r.play_mode = std::string(c.text());
    if (c.next().valid()) return expected_at(c.next(), "')'");
    return ServerMessage{std::move(r)};
  }
  if (h == "reconnect") {
    ReconnectReply r;
    std::optional<Side> s = a1.valid() && a1.text().size() == 1 ? side_from_char(a1.text()[0]) : std::nullopt;
    if (!s || *s == Side::Neutral) return expected_at(a1, "l or r", end_of(root));
    r.side = *s;
    SExpr m = a1.next();
    if (!m.valid() || !m.is_atom()) return expected_at(m, "a play mode", end_of(root));
    r.play_mode = std::string(m.text());
    if (m.next().valid()) return expected_at(m.next(), "')'");
    return ServerMessage{std::move(r)};
  }
  if (h == "server_param") {
    ServerParamMsg m;
    auto v = parse_param_list(root, m.params, 7);
    if (!v) return unexpected(v.error());
    m.version = *v < 18 ? 18 : *v;
    return ServerMessage{std::move(m)};
  }
  if (h == "player_param") {
    PlayerParamMsg m;
    auto v = parse_param_list(root, m.params, 7);
    if (!v) return unexpected(v.error());
    return ServerMessage{std::move(m)};
  }
  if (h == "player_type") {
    PlayerTypeMsg m;
    auto v = parse_param_list(root, m.type, 7);
    if (!v) return unexpected(v.error());
    m.version = *v < 18 ? 18 : *v;
    return ServerMessage{std::move(m)};
  }
  if (h == "change_player_type") {
    ChangePlayerType m;
    if (!num(a1, m.unum)) return expected_at(a1, "a uniform number", end_of(root));
    SExpr t = a1.next();
    if (t.valid()) {
      int ty = 0;
      if (!num(t, ty)) return expected_at(t, "a player type");
      m.type = ty;
      if (t.next().valid()) return expected_at(t.next(), "')'");
    }
    return ServerMessage{m};
  }
  if (h == "score") {
    Score s;
    if (!num(a1, s.time)) return expected_at(a1, "the time", end_of(root));
    if (!num(a1.next(), s.our)) return expected_at(a1.next(), "our score", end_of(root));
    if (!num(a1.next().next(), s.opp)) return expected_at(a1.next().next(), "their score", end_of(root));
    if (a1.next().next().next().valid()) return expected_at(a1.next().next().next(), "')'");
    return ServerMessage{s};
  }
  if (h == "clang") {
    // (clang (ver (p "HELIOS_A" 9) 7 8))
    SExpr v = a1;
    if (v.head() != "ver" || v.size() != 4)
      return expected_at(v, "(ver (p \"Team\" N) Min Max)", end_of(root));
    auto name = parse_object_name(input, v[1]);
    if (!name || name->kind != ObjectKind::Player || !name->team || !name->unum) {
      return expected_at(v[1], "(p \"Team\" Unum [goalie])");
    }
    ClangVer m;
    m.team = *name->team;
    m.unum = *name->unum;
    m.goalie = name->goalie;
    if (!num(v[2], m.min)) return expected_at(v[2], "the minimum clang version");
    if (!num(v[3], m.max)) return expected_at(v[3], "the maximum clang version");
    return ServerMessage{std::move(m)};
  }
  return unexpected("unknown server message '" + std::string(h) + "' at offset " +
                    std::to_string(root.first().offset()));
}

}  // namespace

// ---------------------------------------------------------------- public

std::string_view view_width_name(ViewWidth w) {
  return w == ViewWidth::Narrow ? "narrow" : w == ViewWidth::Wide ? "wide" : "normal";
}
std::string_view view_quality_name(ViewQuality q) { return q == ViewQuality::Low ? "low" : "high"; }
std::optional<ViewWidth> parse_view_width(std::string_view s) {
  if (s == "narrow") return ViewWidth::Narrow;
  if (s == "normal") return ViewWidth::Normal;
  if (s == "wide") return ViewWidth::Wide;
  return std::nullopt;
}
std::optional<ViewQuality> parse_view_quality(std::string_view s) {
  if (s == "high") return ViewQuality::High;
  if (s == "low") return ViewQuality::Low;
  return std::nullopt;
}

std::string_view kind_name(const ServerMessage& m) {
  static constexpr std::string_view kNames[] = {
      "init",  "reconnect",  "server_param", "player_param", "player_type", "see",     "sense_body",
      "hear",  "fullstate",  "think",        "ok",           "error",       "warning", "change_player_type",
      "score", "see_global", "clang"};
  if (const auto* g = std::get_if<SeeGlobal>(&m); g && g->look) return "ok_look";
  return kNames[m.index()];
}

Expected<ServerMessage> parse_server_message(std::string_view text, int version) {
  (void)version;  // the v15-v19 formats are told apart by their content; kept for callers' clarity
  // The per-cycle messages are read straight from the tokens (see the token reader above); the
  // head words decide, so each kind has exactly one parser.
  {
    Lexer lex(text);
    if (lex.next().kind == TokenKind::Open) {
      const Token h = lex.next();
      auto wrap = [](auto r) -> Expected<ServerMessage> {
        if (!r) return unexpected(r.error());
        return ServerMessage{std::move(*r)};
      };
      if (is_atom(h, "see")) return wrap(parse_see(text));
      if (is_atom(h, "sense_body")) return wrap(parse_sense_body(text));
      if (is_atom(h, "see_global"))
        return wrap(read_message<SeeGlobal>(text, "see_global", "", read_see_global));
      if (is_atom(h, "ok") && is_atom(lex.next(), "look")) {
        return wrap(read_message<SeeGlobal>(text, "ok", "look", [](TokenReader& r, SeeGlobal& g) {
          g.look = true;
          return read_see_global(r, g);
        }));
      }
    }
  }
  SExprTree tree;
  if (auto r = tree.parse(text); !r) return unexpected(r.error());
  auto root = single_root(tree);
  if (!root) return unexpected(root.error());
  return parse_root(tree.input(), *root);
}

template <typename T>
static Expected<T> parse_as(std::string_view text, std::string_view head) {
  auto m = parse_server_message(text);
  if (!m) return unexpected(m.error());
  if (auto* v = std::get_if<T>(&*m)) return std::move(*v);
  return unexpected("expected a (" + std::string(head) + " ...) message, got (" + std::string(kind_name(*m)) +
                    " ...)");
}
Expected<See> parse_see(std::string_view text) { return read_message<See>(text, "see", "", read_see); }
Expected<SenseBody> parse_sense_body(std::string_view text) {
  return read_message<SenseBody>(text, "sense_body", "", read_sense_body);
}
Expected<ServerParamMsg> parse_server_param(std::string_view text) {
  return parse_as<ServerParamMsg>(text, "server_param");
}
Expected<PlayerParamMsg> parse_player_param(std::string_view text) {
  return parse_as<PlayerParamMsg>(text, "player_param");
}
Expected<PlayerTypeMsg> parse_player_type(std::string_view text) {
  return parse_as<PlayerTypeMsg>(text, "player_type");
}

std::string serialize(const ServerParams& p, int version) {
  return serialize_params("server_param", p, version);
}
std::string serialize(const PlayerParams& p) {
  return serialize_params("player_param", p, kParamsForMonitor);
}
std::string serialize(const PlayerType& t, int version) {
  return serialize_params("player_type", t, version);
}

void append(std::string& out, const See& s) {
  out += "(see ";
  append_int(out, s.time);
  for (const SeenObject& o : s.objects) {
    out += " (";
    append_object_name(out, o.name);
    // The numbers and markers are written into a local buffer and appended at once: the server
    // serializes ~22 sees a cycle, and per-piece std::string appends were most of the cost.
    char buf[7 * (detail::kMaxNumberChars + 1) + 5];
    char* p = buf;
    auto num = [&p](double v) {
      *p++ = ' ';
      p = detail::write_number(p, v);
    };
    if (o.dist) num(*o.dist);
    num(o.dir);
    if (o.dist_chg) num(*o.dist_chg), num(o.dir_chg.value_or(0.0));
    if (o.body) num(*o.body), num(o.head.value_or(0.0));
    if (o.point_dir) num(*o.point_dir);
    if (o.tackle) *p++ = ' ', *p++ = 't';
    if (o.kick) *p++ = ' ', *p++ = 'k';
    *p++ = ')';
    out.append(buf, p);
  }
  out += ')';
}

void append(std::string& out, const SenseBody& b) {
  out += "(sense_body ";
  append_int(out, b.time);
  out += " (view_mode ";
  append_str(out, view_quality_name(b.view_quality));
  out += ' ';
  append_str(out, view_width_name(b.view_width));
  out += ") (stamina ";
  append_number(out, b.stamina);
  sp(out, b.effort);
  if (b.stamina_capacity) sp(out, *b.stamina_capacity);
  out += ") (speed ";
  append_number(out, b.speed);
  sp(out, b.speed_dir);
  out += ") (head_angle ";
  append_number(out, b.head_angle);
  auto count = [&out](std::string_view n, int v) {
    out += ") (";
    append_str(out, n);
    out += ' ';
    append_int(out, v);
  };
  count("kick", b.kick);
  count("dash", b.dash);
  count("turn", b.turn);
  count("say", b.say);
  count("turn_neck", b.turn_neck);
  count("catch", b.catch_count);
  count("move", b.move);
  count("change_view", b.change_view);
  if (b.change_focus) count("change_focus", *b.change_focus);
  out += ')';
  append_arm(out, b.arm);
  out += " (focus (target ";
  if (b.focus_target) {
    out += side_char(b.focus_target->side);
    out += ' ';
    append_int(out, b.focus_target->unum);
  } else {
    out += "none";
  }
  out += ") (count ";
  append_int(out, b.focus_count);
  out += ")) (tackle (expires ";
  append_int(out, b.tackle_expires);
  out += ") (count ";
  append_int(out, b.tackle_count);
  out += ")) (collision";
  if (!b.collision_ball && !b.collision_player && !b.collision_post) out += " none";
  if (b.collision_ball) out += " (ball)";
  if (b.collision_player) out += " (player)";
  if (b.collision_post) out += " (post)";
  out += ')';
  if (b.foul_charged) {
    out += " (foul (charged ";
    append_int(out, *b.foul_charged);
    out += ") (card ";
    append_str(out, card_word(b.card));
    out += "))";
  }
  if (b.focus_point_dist) {
    out += " (focus_point ";
    append_number(out, *b.focus_point_dist);
    sp(out, b.focus_point_dir.value_or(0.0));
    out += ')';
  }
  out += ')';
}

std::string to_string(const ServerMessage& msg) {
  std::string out;
  out.reserve(256);
  std::visit(
      [&out](const auto& m) {
        using T = std::decay_t<decltype(m)>;
        if constexpr (std::is_same_v<T, See> || std::is_same_v<T, SenseBody>) {
          out.reserve(4096);
          append(out, m);
        } else if constexpr (std::is_same_v<T, Hear>) {
          append_hear(out, m);
        } else if constexpr (std::is_same_v<T, Fullstate>) {
          append_fullstate(out, m);
        } else if constexpr (std::is_same_v<T, SeeGlobal>) {
          append_see_global(out, m);
        } else if constexpr (std::is_same_v<T, ServerParamMsg>) {
          out = serialize(m.params, m.version);
        } else if constexpr (std::is_same_v<T, PlayerParamMsg>) {
          out = serialize(m.params);
        } else if constexpr (std::is_same_v<T, PlayerTypeMsg>) {
          out = serialize(m.type, m.version);
        } else if constexpr (std::is_same_v<T, Think>) {
          out += "(think)";
        } else if constexpr (std::is_same_v<T, InitReply>) {
          out += "(init";
          if (m.side) out += ' ', out += side_char(*m.side);
          if (m.unum) out += ' ', append_int(out, *m.unum);
          out += ' ';
          append_str(out, m.play_mode);
          out += ')';
        } else if constexpr (std::is_same_v<T, ReconnectReply>) {
          out += "(reconnect ";
          out += side_char(m.side);
          out += ' ';
          append_str(out, m.play_mode);
          out += ')';
        } else if constexpr (std::is_same_v<T, Ok>) {
          out += "(ok ";
          append_str(out, m.command);
          if (!m.rest.empty()) out += ' ', append_str(out, m.rest);
          out += ')';
        } else if constexpr (std::is_same_v<T, ErrorMsg> || std::is_same_v<T, Warning>) {
          out += std::is_same_v<T, ErrorMsg> ? "(error " : "(warning ";
          append_str(out, m.text);
          out += ')';
        } else if constexpr (std::is_same_v<T, ChangePlayerType>) {
          out += "(change_player_type ";
          append_int(out, m.unum);
          if (m.type) out += ' ', append_int(out, *m.type);
          out += ')';
        } else if constexpr (std::is_same_v<T, Score>) {
          out += "(score ";
          append_int(out, m.time);
          out += ' ';
          append_int(out, m.our);
          out += ' ';
          append_int(out, m.opp);
          out += ')';
        } else if constexpr (std::is_same_v<T, ClangVer>) {
          out += "(clang (ver (p ";
          append_quoted(out, m.team);
          out += ' ';
          append_int(out, m.unum);
          if (m.goalie) out += " goalie";
          out += ") ";
          append_int(out, m.min);
          out += ' ';
          append_int(out, m.max);
          out += "))";
        }
      },
      msg);
  return out;
}

}  // namespace unison::protocol
