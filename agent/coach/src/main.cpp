// unison-coach: the Unison online coach (helios-base's sample_coach role). Options in helios-base
// style: -h HOST -p PORT (6002) -t TEAM; it assigns heterogeneous player types at kick-off.

#include <atomic>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <iostream>

#include "unison/cli/options.hpp"

#include "unison/coach/coach_client.hpp"
#include "unison/net/udp_transport.hpp"

namespace po = unison::cli::po;

namespace {
// Set by SIGINT/SIGTERM; a signal handler can only reach a global.
std::atomic<bool> g_stop{false};
void on_signal(int) { g_stop.store(true); }

std::string default_formations() {
  for (const char* dir : {"formations", "../formations", UNISON_DEFAULT_FORMATIONS})
    if (std::filesystem::exists(std::filesystem::path(dir) / "normal.conf")) return dir;
  return UNISON_DEFAULT_FORMATIONS;
}
}  // namespace

int main(int argc, char** argv) {
  using namespace unison;
  CoachOptions o;
  std::string host = "127.0.0.1", formations = default_formations(), log_level = "info", config;
  std::uint16_t port = 6002;
  bool no_hetero = false;
  po::options_description desc("unison-coach options");
  // clang-format off
  desc.add_options()
    ("help", "print this help and exit")
    ("host,h", po::value(&host)->default_value(host), "server host")
    ("port,p", po::value(&port)->default_value(port), "server online-coach port")
    ("team,t", po::value(&o.team)->default_value(o.team), "team name")
    ("version", po::value(&o.version)->default_value(o.version), "protocol version (18 or 19)")
    ("config", po::value(&config), "read options from this file (name = value lines)")
    ("log-dir", po::value(&o.log_dir), "write <TEAM>-coach.json (types, roles, assignment) into this folder")
    ("formations", po::value(&formations)->default_value(formations),
     "folder of the formation files (the roles come from normal.conf)")
    ("no-hetero", po::bool_switch(&no_hetero), "do not change player types (only watch)")
    ("wait-cycles", po::value(&o.wait_cycles)->default_value(o.wait_cycles),
     "views at time 0 before assigning types without the full team")
    ("server-timeout", po::value(&o.server_timeout_ms)->default_value(o.server_timeout_ms),
     "[ms] exit when the server is silent this long")
    ("log-level", po::value(&log_level)->default_value(log_level), "debug | info | warn | error");
  // clang-format on
  po::variables_map vm;
  if (auto status = cli::parse({.program = "unison-coach", .visible = &desc, .config_option = "config"}, argc,
                               argv, vm))
    return *status;
  if (o.version < 5 || o.version > 19) {
    std::fprintf(stderr, "unison-coach: --version %d is not supported (5..19)\n", o.version);
    return 2;
  }
  o.hetero = !no_hetero;
  const auto level = cli::parse_log_level(log_level);
  if (!level) {
    std::fprintf(stderr, "unison-coach: --log-level: %s\n", level.error().to_string().c_str());
    return 2;
  }
  StreamLogger log(*level, stderr, o.team + " coach");
  std::array<RoleDemand, kMaxPlayers> roles = default_role_demands();
  if (auto f = load_formation(std::filesystem::path(formations) / "normal.conf")) {
    roles = role_demands(*f);
  } else {
    std::fprintf(stderr, "unison-coach: %s; using helios-base's 4-3-3 role table\n",
                 f.error().to_string().c_str());
  }
  auto addr = net::resolve_host(host);
  if (!addr) {
    std::fprintf(stderr, "unison-coach: %s\n", addr.error().to_string().c_str());
    return 2;
  }
  net::UdpOptions uo;
  uo.bind_address = (*addr == "127.0.0.1") ? "127.0.0.1" : "0.0.0.0";
  auto udp = net::UdpTransport::open(uo);
  if (!udp) {
    std::fprintf(stderr, "unison-coach: %s\n", udp.error().to_string().c_str());
    return 2;
  }
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
  CoachClient client(*udp, net::Endpoint{*addr, port}, o, roles, log);
  if (auto c = client.connect(&g_stop); !c) {
    std::fprintf(stderr, "unison-coach: %s\n", c.error().to_string().c_str());
    return 1;
  }
  const CoachSummary s = client.run(&g_stop);
  std::string types;
  for (int i = 0; i < kMaxPlayers; ++i) types += (i ? " " : "") + std::to_string(client.team().type[i]);
  std::fprintf(
      stderr,
      "unison-coach %s %c: exit: %s; %s mode, %d see_global, %d thinks, %d datagrams received (%d dropped "
      "as garbage, %d errors, %d warnings), %d sent; %d type changes sent, %d confirmed; types by unum: %s\n",
      o.team.c_str(), side_char(client.side()), s.exit_reason.c_str(), s.synch ? "synch" : "real-time",
      s.see_globals, s.thinks, s.datagrams, s.garbage, s.server_errors, s.warnings, s.sent, s.changes_sent,
      s.changes_ok, types.c_str());
  return 0;
}
