#include "coach_commands.hpp"

#include <fmt/core.h>

#include <algorithm>

#include "../protocol_versions.hpp"
#include "scan.hpp"
#include "unison/server/coach_view.hpp"

namespace unison::server {

using detail::Scan;

namespace {
/// [characters] rcssserver's say buffer: the longest unquoted say read.
constexpr std::size_t kSayScanMax = 8192;
/// [characters] %15[^ ()]: the longest on/off word read.
constexpr std::size_t kModeScanMax = 15;
}  // namespace

std::string team_names_reply(const Match& m) {
  std::string out = "(ok team_names";
  if (!m.team(Side::Left).name.empty()) out += fmt::format(" (team l {})", m.team(Side::Left).name);
  if (!m.team(Side::Right).name.empty()) out += fmt::format(" (team r {})", m.team(Side::Right).name);
  out += ")\n";  // rcssserver ends this reply with std::endl
  return out;
}

std::string check_ball_reply(const ServerParams& sp, const Match& m) {
  return fmt::format("(ok check_ball {} {})", m.time(), to_string(ball_position(sp, m.ball().pos)));
}

std::optional<bool> read_on_off(std::string_view text, std::string_view word) {
  Scan s(text);
  std::optional<std::string_view> mode;
  if (s.lit('(') && s.word(word)) {
    s.ws();
    mode = s.set(detail::mode_char, kModeScanMax);
  }
  if (!mode || (*mode != "on" && *mode != "off")) return std::nullopt;
  return *mode == "on";
}

std::optional<long> read_compression(std::string_view text) {
  Scan s(text);
  std::optional<long> level;
  if (s.lit('(') && s.word("compression")) level = s.integer();
  if (!level || *level > kMaxCompressionLevel) return std::nullopt;
  return level;
}

std::string compression_reply(long level) {
  if (level <= 0) return fmt::format("(ok compression {})", level);
  return "(warning compression_unsupported)";
}

std::optional<std::string_view> read_unquoted_say(std::string_view text) {
  Scan s(text);
  if (!s.lit('(') || !s.nonspace()) return std::nullopt;
  s.ws();
  return s.set(detail::say_char, kSayScanMax);
}

std::string fit_coach_say(std::string_view said, int say_coach_msg_size) {
  std::string out(said);
  const auto max = static_cast<std::size_t>(std::max(0, say_coach_msg_size));
  if (out.size() > max)
    out.resize(max);
  else if (!out.empty() && out.back() == ')')
    out.pop_back();
  return out;
}

}  // namespace unison::server
