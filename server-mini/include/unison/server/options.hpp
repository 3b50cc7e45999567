#pragma once
// The server's options: every rcssserver ServerParams field as `server::NAME=VALUE`, every
// PlayerParams field as `player::NAME=VALUE` (names and defaults from the X-macro tables of
// core/model params.hpp), and our own `mini::` options (table below). One table drives the
// command line, the config file and --help.
//
// Why a small table-driven parser instead of Boost.program_options: rcssserver's syntax is
// `server::port=6000` as a bare argument (no leading dashes), config files use the same
// `server::name = value` lines, and the X-macro tables already hand us a typed reference to
// every field through for_each(); Boost.program_options would need the tables re-expressed as
// option_descriptions plus a custom extra_parser for the dash-less form, for no gain.
//
// Booleans take true/false, on/off, yes/no, 1/0 (case-insensitive; rcssserver accepts the same
// words). rcssserver's quirk that any unquoted value beginning with "on"/"off" is read as a
// boolean (so `server::game_log_fixed_name=offside` refuses to start, SPEC §0.1) is NOT
// reproduced: a string option takes its value verbatim, a boolean option refuses anything else.

#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "unison/base/expected.hpp"
#include "unison/model/params.hpp"

namespace unison::server {

// X(type, name, default, doc) — the options no real rcssserver has (prefix mini::).
#define UNISON_MINI_PARAMS(X)                                                                              \
  X(std::string, bind, "127.0.0.1",                                                                        \
    "address every UDP socket binds to; 0.0.0.0 serves other hosts (rcssserver binds all)")                \
  X(std::int64_t, seed, -1,                                                                                \
    "seed of the server's noise and referee randomness; -1 = from the clock like rcssserver. "             \
    "Same seed + same client commands => identical rcg")                                                   \
  X(int, synch_timeout_ms, 1250, "[ms] synch mode: longest wait for (done) from every client per cycle")   \
  X(int, synch_max_misses, 20,                                                                             \
    "synch mode: the server ends the match after this many cycles that timed out (rcssserver: 20)")        \
  X(double, comm_breakdown_every, 0.0,                                                                     \
    "[s of game time] every S seconds a communication breakdown starts (0 = never)")                       \
  X(double, comm_breakdown_max, 0.0,                                                                       \
    "[s] a breakdown lasts U[0,D] seconds; no player hears a teammate's say during it")                    \
  X(double, comm_drop, 0.0, "probability that each player say is lost (0..1)")                             \
  X(int, max_datagram, 8192, "[bytes] longer datagrams are dropped and counted (rcssserver buffer: 8192)") \
  X(int, before_kick_off_step_ms, 50,                                                                      \
    "[ms] synch mode: shortest wall time of a step before the first kick-off (rcssserver sleeps 50 ms "    \
    "while time is 0)")

/// Our own options (mini::NAME).
struct MiniParams {
#define UNISON_MINI_DECLARE(type, name, def, doc) type name = def;
  UNISON_MINI_PARAMS(UNISON_MINI_DECLARE)
#undef UNISON_MINI_DECLARE
  template <typename F>
  void for_each(F&& f) {
#define UNISON_MINI_VISIT(type, name, def, doc) f(std::string_view{#name}, name);
    UNISON_MINI_PARAMS(UNISON_MINI_VISIT)
  }
  template <typename F>
  void for_each(F&& f) const {
    UNISON_MINI_PARAMS(UNISON_MINI_VISIT)
#undef UNISON_MINI_VISIT
  }
  friend bool operator==(const MiniParams&, const MiniParams&) = default;
};

/// Everything the server is configured with.
struct Options {
  ServerParams server;
  PlayerParams player;
  MiniParams mini;
  bool help = false;                      ///< --help / -h was given
  std::vector<std::string> config_files;  ///< --config FILE, in the order read
};

/// Sets one option by its full name ("server::port", "player::random_seed", "mini::seed").
/// `where` names the source for the error ("command line", "conf/x.conf:12").
/// Errors: "unknown option 'server::prot'", "server::port: 'abc' is not an integer".
Expected<void> set_option(Options& o, std::string_view name, std::string_view value, std::string_view where);

/// Reads `name = value` / `name=value` lines; '#' starts a comment; blank lines are skipped;
/// values may be quoted with " or '. Errors name file:line.
Expected<void> apply_config_text(Options& o, std::string_view text, std::string_view filename);
/// Reads and applies a config file (apply_config_text).
Expected<void> load_config_file(Options& o, const std::string& path);

/// Parses the command line (without argv[0]): `server::x=v`, `--server::x=v`, `--server::x v`,
/// `--config FILE` / `--config=FILE` (applied at its position, so later arguments override it),
/// `-h` / `--help`. Runs validate() at the end.
Expected<Options> parse_command_line(std::span<const std::string_view> args);
Expected<Options> parse_command_line(int argc, const char* const* argv);

/// Cross-checks values that would make the server misbehave (ports, steps, probabilities...).
Expected<void> validate(const Options& o);

/// The --help text: usage, then every option with type and default, one a line, from the tables.
std::string help_text();

/// The value of an option as it would be written in a config file (for tests and --help).
Expected<std::string> get_option(const Options& o, std::string_view name);

}  // namespace unison::server
