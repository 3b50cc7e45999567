#include "unison/server/options.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <fstream>
#include <limits>
#include <optional>
#include <sstream>
#include <type_traits>

namespace unison::server {
namespace {

std::string lower(std::string_view s) {
  std::string r(s);
  for (char& c : r) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return r;
}

std::string_view trim(std::string_view s) {
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.front()))) s.remove_prefix(1);
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back()))) s.remove_suffix(1);
  return s;
}

/// Removes one pair of matching surrounding quotes ("..." or '...').
std::string_view unquote(std::string_view s) {
  if (s.size() >= 2 && (s.front() == '"' || s.front() == '\'') && s.back() == s.front())
    return s.substr(1, s.size() - 2);
  return s;
}

template <typename Int>
std::optional<Int> parse_integer(std::string_view s) {
  if (!s.empty() && s.front() == '+') s.remove_prefix(1);
  Int v{};
  const auto* end = s.data() + s.size();
  auto [p, ec] = std::from_chars(s.data(), end, v);
  if (ec != std::errc{} || p != end || s.empty()) return std::nullopt;
  return v;
}

std::optional<double> parse_real(std::string_view s) {
  if (!s.empty() && s.front() == '+') s.remove_prefix(1);
  double v{};
  const auto* end = s.data() + s.size();
  auto [p, ec] = std::from_chars(s.data(), end, v);
  if (ec != std::errc{} || p != end || s.empty() || !std::isfinite(v)) return std::nullopt;
  return v;
}

std::optional<bool> parse_bool(std::string_view s) {
  const std::string l = lower(s);
  if (l == "true" || l == "on" || l == "yes" || l == "1") return true;
  if (l == "false" || l == "off" || l == "no" || l == "0") return false;
  return std::nullopt;
}

// One overload per field type of the tables: the value text -> the field, or an error text.
std::optional<std::string> assign(bool& f, std::string_view v) {
  auto b = parse_bool(v);
  if (!b) return fmt::format("'{}' is not a boolean (true/false, on/off, yes/no, 1/0)", v);
  f = *b;
  return std::nullopt;
}
std::optional<std::string> assign(int& f, std::string_view v) {
  auto i = parse_integer<int>(v);
  if (!i) return fmt::format("'{}' is not an integer", v);
  f = *i;
  return std::nullopt;
}
std::optional<std::string> assign(std::int64_t& f, std::string_view v) {
  auto i = parse_integer<std::int64_t>(v);
  if (!i) return fmt::format("'{}' is not an integer", v);
  f = *i;
  return std::nullopt;
}
std::optional<std::string> assign(double& f, std::string_view v) {
  auto d = parse_real(v);
  if (!d) return fmt::format("'{}' is not a finite number", v);
  f = *d;
  return std::nullopt;
}
std::optional<std::string> assign(std::string& f, std::string_view v) {
  f = std::string(v);
  return std::nullopt;
}

std::string show(bool v) { return v ? "true" : "false"; }
std::string show(int v) { return std::to_string(v); }
std::string show(std::int64_t v) { return std::to_string(v); }
std::string show(double v) { return fmt::format("{}", v); }
std::string show(const std::string& v) { return fmt::format("'{}'", v); }

template <typename T>
constexpr std::string_view type_name() {
  if constexpr (std::is_same_v<T, bool>)
    return "bool";
  else if constexpr (std::is_same_v<T, int> || std::is_same_v<T, std::int64_t>)
    return "int";
  else if constexpr (std::is_same_v<T, double>)
    return "real";
  else
    return "string";
}

/// Visits the field named `name` of the group `group` ("server", "player", "mini").
template <typename F>
bool visit_option(Options& o, std::string_view group, std::string_view name, F&& f) {
  bool found = false;
  auto pick = [&](std::string_view n, auto& field) {
    if (!found && n == name) {
      found = true;
      f(field);
    }
  };
  if (group == "server")
    o.server.for_each(pick);
  else if (group == "player")
    o.player.for_each(pick);
  else if (group == "mini")
    o.mini.for_each(pick);
  return found;
}

}  // namespace

Expected<void> set_option(Options& o, std::string_view name, std::string_view value, std::string_view where) {
  const auto sep = name.find("::");
  if (sep == std::string_view::npos)
    return unexpected(fmt::format("option '{}' has no group (server::, player:: or mini::)", name),
                      std::string(where));
  const auto group = name.substr(0, sep);
  const auto field = name.substr(sep + 2);
  value = unquote(trim(value));
  std::optional<std::string> err;
  const bool found = visit_option(o, group, field, [&](auto& f) { err = assign(f, value); });
  if (!found) return unexpected(fmt::format("unknown option '{}'", name), std::string(where));
  if (err) return unexpected(fmt::format("{}: {}", name, *err), std::string(where));
  return {};
}

Expected<std::string> get_option(const Options& o, std::string_view name) {
  const auto sep = name.find("::");
  if (sep == std::string_view::npos) return unexpected(fmt::format("unknown option '{}'", name));
  Options copy = o;
  std::string out;
  if (!visit_option(copy, name.substr(0, sep), name.substr(sep + 2), [&](auto& f) { out = show(f); }))
    return unexpected(fmt::format("unknown option '{}'", name));
  return out;
}

Expected<void> apply_config_text(Options& o, std::string_view text, std::string_view filename) {
  int line_no = 0;
  while (!text.empty()) {
    const auto nl = text.find('\n');
    std::string_view line = text.substr(0, nl);
    text = nl == std::string_view::npos ? std::string_view{} : text.substr(nl + 1);
    ++line_no;
    const std::string where = fmt::format("{}:{}", filename, line_no);
    // '#' outside quotes starts a comment.
    char quote = 0;
    for (std::size_t i = 0; i < line.size(); ++i) {
      const char c = line[i];
      if (quote != 0) {
        if (c == quote) quote = 0;
      } else if (c == '"' || c == '\'') {
        quote = c;
      } else if (c == '#') {
        line = line.substr(0, i);
        break;
      }
    }
    line = trim(line);
    if (line.empty()) continue;
    const auto eq = line.find('=');
    if (eq == std::string_view::npos)
      return unexpected(fmt::format("expected 'name = value', got '{}'", line), where);
    const auto name = trim(line.substr(0, eq));
    auto r = set_option(o, name, line.substr(eq + 1), where);
    if (!r) return r;
  }
  return {};
}

Expected<void> load_config_file(Options& o, const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return unexpected(fmt::format("cannot open config file '{}'", path));
  std::stringstream ss;
  ss << in.rdbuf();
  o.config_files.push_back(path);
  return apply_config_text(o, ss.str(), path);
}

Expected<Options> parse_command_line(std::span<const std::string_view> args) {
  Options o;
  for (std::size_t i = 0; i < args.size(); ++i) {
    std::string_view a = args[i];
    const std::string where = fmt::format("command line argument {} '{}'", i + 1, a);
    if (a == "-h" || a == "--help" || a == "-help") {
      o.help = true;
      continue;
    }
    if (a == "--config" || a == "-config") {
      if (i + 1 >= args.size()) return unexpected("--config needs a file name", where);
      auto r = load_config_file(o, std::string(args[++i]));
      if (!r) return unexpected(r.error());
      continue;
    }
    if (a.starts_with("--config=")) {
      auto r = load_config_file(o, std::string(a.substr(9)));
      if (!r) return unexpected(r.error());
      continue;
    }
    bool dashed = false;
    while (a.starts_with("-")) {
      a.remove_prefix(1);
      dashed = true;
    }
    const auto eq = a.find('=');
    if (eq != std::string_view::npos) {
      auto r = set_option(o, a.substr(0, eq), a.substr(eq + 1), where);
      if (!r) return unexpected(r.error());
    } else if (dashed && a.find("::") != std::string_view::npos && i + 1 < args.size()) {
      auto r = set_option(o, a, args[++i], where);
      if (!r) return unexpected(r.error());
    } else {
      return unexpected(fmt::format("expected 'group::name=value', got '{}' (try --help)", args[i]), where);
    }
  }
  auto v = validate(o);
  if (!v) return unexpected(v.error());
  return o;
}

Expected<Options> parse_command_line(int argc, const char* const* argv) {
  std::vector<std::string_view> args;
  for (int i = 1; i < argc; ++i) args.emplace_back(argv[i]);
  return parse_command_line(std::span<const std::string_view>(args));
}

Expected<void> validate(const Options& o) {
  const auto& s = o.server;
  auto port_ok = [](int p) { return p > 0 && p < 65536; };
  if (!port_ok(s.port)) return unexpected(fmt::format("server::port {} is not a UDP port", s.port));
  if (!port_ok(s.coach_port))
    return unexpected(fmt::format("server::coach_port {} is not a UDP port", s.coach_port));
  if (!port_ok(s.olcoach_port))
    return unexpected(fmt::format("server::olcoach_port {} is not a UDP port", s.olcoach_port));
  if (s.port == s.coach_port || s.port == s.olcoach_port || s.coach_port == s.olcoach_port)
    return unexpected("server::port, server::coach_port and server::olcoach_port must differ");
  if (s.simulator_step <= 0) return unexpected("server::simulator_step must be > 0 [ms]");
  if (s.send_step <= 0) return unexpected("server::send_step must be > 0 [ms]");
  if (s.slow_down_factor <= 0) return unexpected("server::slow_down_factor must be > 0");
  if (s.half_time_cycles() <= 0) return unexpected("server::half_time must give at least one cycle");
  if (s.nr_normal_halfs < 0 || s.nr_extra_halfs < 0) return unexpected("number of halves must be >= 0");
  if (s.game_log_version != 5 && s.game_log_version != 6)
    return unexpected(
        fmt::format("server::game_log_version {}: only 5 and 6 (text) are written", s.game_log_version));
  if (s.game_log_compression < 0 || s.game_log_compression > 9)
    return unexpected("server::game_log_compression must be 0..9");
  if (s.text_log_compression < 0 || s.text_log_compression > 9)
    return unexpected("server::text_log_compression must be 0..9");
  const auto& m = o.mini;
  if (m.bind.empty()) return unexpected("mini::bind must not be empty");
  if (m.synch_timeout_ms <= 0) return unexpected("mini::synch_timeout_ms must be > 0");
  if (m.synch_max_misses <= 0) return unexpected("mini::synch_max_misses must be > 0");
  if (m.comm_breakdown_every < 0.0 || m.comm_breakdown_max < 0.0)
    return unexpected("mini::comm_breakdown_every/max must be >= 0 [s]");
  if (m.comm_drop < 0.0 || m.comm_drop > 1.0)
    return unexpected("mini::comm_drop must be a probability in [0,1]");
  if (m.max_datagram < 16) return unexpected("mini::max_datagram must be >= 16 bytes");
  if (o.player.player_types < 1) return unexpected("player::player_types must be >= 1");
  return {};
}

std::string help_text() {
  std::string out =
      "Usage: unison-server [--config FILE] [group::name=value ...]\n"
      "  An rcssserver-compatible soccer server. Options take rcssserver's names and defaults;\n"
      "  `--server::name value` and `--config FILE` (lines 'group::name = value', '#' comments)\n"
      "  are accepted too. Booleans: true/false, on/off, yes/no, 1/0.\n\n"
      "Our own options:\n";
  const Options defaults;
  {
#define UNISON_MINI_HELP(type, name, def, doc)                                              \
  out += fmt::format("  mini::{}=<{}>  (default {})\n      {}\n", #name, type_name<type>(), \
                     show(defaults.mini.name), doc);
    UNISON_MINI_PARAMS(UNISON_MINI_HELP)
#undef UNISON_MINI_HELP
  }
  out += "\nrcssserver server parameters:\n";
  defaults.server.for_each([&](std::string_view n, const auto& f) {
    out +=
        fmt::format("  server::{}=<{}>  (default {})\n", n, type_name<std::decay_t<decltype(f)>>(), show(f));
  });
  out += "\nrcssserver heterogeneous player parameters:\n";
  defaults.player.for_each([&](std::string_view n, const auto& f) {
    out +=
        fmt::format("  player::{}=<{}>  (default {})\n", n, type_name<std::decay_t<decltype(f)>>(), show(f));
  });
  return out;
}

}  // namespace unison::server
