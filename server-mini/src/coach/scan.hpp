#pragma once
// Scan: reads a command the way rcssserver's sscanf() formats read it, so that the trainer and
// online-coach commands get rcssserver's exact replies (coach.cpp parses every command with one
// sscanf format; which conversions succeed decides between (ok ...), illegal_object_form and
// illegal_command_form). Private to server-mini.
//
// The sscanf rules reproduced: a space in the format skips any amount of whitespace (also none);
// a literal character must match; %d / %lf / %s skip leading whitespace, %[set] does not; %lf is
// strtod (accepts "nan", "inf", and "1e400" as inf); a failed conversion stops the scan.

#include <cctype>
#include <cstdlib>
#include <optional>
#include <string>
#include <string_view>

namespace unison::server::detail {

class Scan {
 public:
  explicit Scan(std::string_view s) : s_(s) {}

  /// A format space: skips whitespace.
  void ws() {
    while (pos_ < s_.size() && std::isspace(static_cast<unsigned char>(s_[pos_]))) ++pos_;
  }
  /// A literal character (after skipping whitespace when `skip`).
  bool lit(char c, bool skip = true) {
    if (skip) ws();
    if (pos_ < s_.size() && s_[pos_] == c) {
      ++pos_;
      return true;
    }
    return false;
  }
  /// A literal word (sscanf matches it character by character, no whitespace inside).
  bool word(std::string_view w) {
    ws();
    if (s_.substr(pos_, w.size()) != w) return false;
    pos_ += w.size();
    return true;
  }
  /// %N[set]: at least one character of `in_set`, at most `max`; no whitespace skipping.
  template <typename Pred>
  std::optional<std::string_view> set(Pred in_set, std::size_t max = 127) {
    const std::size_t b = pos_;
    while (pos_ < s_.size() && pos_ - b < max && in_set(s_[pos_])) ++pos_;
    if (pos_ == b) return std::nullopt;
    return s_.substr(b, pos_ - b);
  }
  /// %Ns: a run of non-whitespace characters after skipping whitespace.
  std::optional<std::string_view> nonspace(std::size_t max = 127) {
    ws();
    return set([](char c) { return !std::isspace(static_cast<unsigned char>(c)); }, max);
  }
  /// %lf (strtod).
  std::optional<double> number() {
    ws();
    const std::string tail(s_.substr(pos_, 64));
    char* end = nullptr;
    const double v = std::strtod(tail.c_str(), &end);
    if (end == tail.c_str()) return std::nullopt;
    pos_ += static_cast<std::size_t>(end - tail.c_str());
    return v;
  }
  /// %d (strtol, base 10).
  std::optional<long> integer() {
    ws();
    const std::string tail(s_.substr(pos_, 32));
    char* end = nullptr;
    const long v = std::strtol(tail.c_str(), &end, 10);
    if (end == tail.c_str()) return std::nullopt;
    pos_ += static_cast<std::size_t>(end - tail.c_str());
    return v;
  }
  [[nodiscard]] std::size_t pos() const { return pos_; }
  [[nodiscard]] std::string_view rest() const { return s_.substr(pos_); }
  [[nodiscard]] bool at_end() const { return pos_ >= s_.size(); }

 private:
  std::string_view s_;
  std::size_t pos_ = 0;
};

/// rcssserver's command-name scanset [-0-9a-zA-Z.+*/?<>_].
inline bool command_char(char c) {
  const auto u = static_cast<unsigned char>(c);
  if (std::isalnum(u)) return true;
  switch (c) {
    case '-':
    case '.':
    case '+':
    case '*':
    case '/':
    case '?':
    case '<':
    case '>':
    case '_': return true;
    default: return false;
  }
}

/// [-0-9a-zA-Z ().+*/?<>_]: rcssserver's say character set (player.cpp say, the trainer's
/// SAY_MESSAGE_SCAN_FORMAT): the command-name set plus the space and the parentheses.
inline bool say_char(char c) { return command_char(c) || c == ' ' || c == '(' || c == ')'; }

/// %15[^ ()]: an on/off mode word.
inline bool mode_char(char c) {
  return c != ' ' && c != '(' && c != ')' && !std::isspace(static_cast<unsigned char>(c));
}

/// The head word of a command: " ( %127[-0-9a-zA-Z.+*/?<>_] "; nullopt when rcssserver's
/// sscanf would fail (the reply is then (error illegal_command_form)).
inline std::optional<std::string> command_name(std::string_view text) {
  Scan s(text);
  if (!s.lit('(')) return std::nullopt;
  s.ws();
  auto w = s.set(command_char);
  if (!w) return std::nullopt;
  return std::string(*w);
}

}  // namespace unison::server::detail
