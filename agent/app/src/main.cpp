// unison-player: one Unison player. Options in helios-base style (-h HOST -p PORT -t TEAM -g);
// every option can also come from a config file (--config FILE, "name = value" lines).

#include <atomic>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <iostream>

#include "unison/cli/options.hpp"

#include "unison/app/player_client.hpp"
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

std::string default_models() {
  for (const char* dir : {"learning/models", "../learning/models", UNISON_DEFAULT_MODELS})
    if (std::filesystem::exists(std::filesystem::path(dir) / "projector.nn")) return dir;
  return UNISON_DEFAULT_MODELS;
}
}  // namespace

int main(int argc, char** argv) {
  using namespace unison;
  PlayerOptions o;
  std::string strategy = "paper", config, formations = default_formations(), log_level = "info";
  std::string comm = "on", models = default_models(), method = "greedy";
  int unum = 0;
  po::options_description desc("unison-player options");
  // clang-format off
  desc.add_options()
    ("help", "print this help and exit")
    ("host,h", po::value(&o.host)->default_value(o.host), "server host")
    ("port,p", po::value(&o.port)->default_value(o.port), "server player port")
    ("team,t", po::value(&o.team)->default_value(o.team), "team name")
    ("goalie,g", po::bool_switch(&o.goalie), "connect as the goalie")
    ("unum", po::value(&unum), "reconnect as this uniform number (1..11) instead of a new init")
    ("version", po::value(&o.version)->default_value(o.version), "protocol version (18 or 19)")
    ("gaussian-see", po::bool_switch(&o.gaussian_see), "ask rcssserver 19 for Gaussian observation noise")
    ("config", po::value(&config), "read options from this file (name = value lines)")
    ("log-dir", po::value(&o.log_dir), "write the decision log (JSON Lines) into this folder")
    ("transcript", po::bool_switch(&o.transcript),
     "with --log-dir: also write every datagram received and sent (<team>-<unum>.msgs, for unison-wmreplay)")
    ("ready-file", po::value(&o.ready_file), "create this file once the server accepted the init")
    ("strategy", po::value(&strategy)->default_value(strategy),
     "paper (the coordination paper: prioritized assignment by mental simulation) | default | solo")
    ("comm", po::value(&comm)->default_value(comm), "on | off: off = never say, ignore what teammates say")
    ("models", po::value(&models)->default_value(models), "folder of projector.nn and dynamics.nn (paper)")
    ("assignment", po::value(&method)->default_value(method),
     "paper: greedy (eq. 3, the paper's) | optimal (eq. 1, Hungarian)")
    ("formations", po::value(&formations)->default_value(formations), "folder of the formation files")
    ("server-timeout", po::value(&o.server_timeout_ms)->default_value(o.server_timeout_ms),
     "[ms] exit when the server is silent this long")
    ("log-level", po::value(&log_level)->default_value(log_level), "debug | info | warn | error");
  // clang-format on
  po::variables_map vm;
  if (auto status = cli::parse({.program = "unison-player", .visible = &desc, .config_option = "config"},
                               argc, argv, vm))
    return *status;
  if (o.version != 18 && o.version != 19) {
    std::fprintf(stderr, "unison-player: --version %d is not supported (18 or 19)\n", o.version);
    return 2;
  }
  if (vm.count("unum")) {
    if (unum < 1 || unum > kMaxPlayers) {
      std::fprintf(stderr, "unison-player: --unum %d is not 1..11\n", unum);
      return 2;
    }
    o.unum = unum;
  }
  auto st = parse_strategy(strategy);
  if (!st) {
    std::fprintf(stderr, "unison-player: --strategy: %s\n", st.error().to_string().c_str());
    return 2;
  }
  o.strategy = *st;
  if (comm != "on" && comm != "off") {
    std::fprintf(stderr, "unison-player: --comm '%s' is not on or off\n", comm.c_str());
    return 2;
  }
  o.comm = comm == "on";
  if (method != "greedy" && method != "optimal") {
    std::fprintf(stderr, "unison-player: --assignment '%s' is not greedy or optimal\n", method.c_str());
    return 2;
  }
  o.models_dir = models;
  const auto level = cli::parse_log_level(log_level);
  if (!level) {
    std::fprintf(stderr, "unison-player: --log-level: %s\n", level.error().to_string().c_str());
    return 2;
  }
  StreamLogger log(*level, stderr, o.team + (o.goalie ? " goalie" : " player"));
  auto fset = load_formation_set(formations);
  if (!fset) {
    std::fprintf(stderr, "unison-player: %s\n", fset.error().to_string().c_str());
    return 2;
  }
  auto addr = net::resolve_host(o.host);
  if (!addr) {
    std::fprintf(stderr, "unison-player: %s\n", addr.error().to_string().c_str());
    return 2;
  }
  net::UdpOptions uo;
  uo.bind_address = (*addr == "127.0.0.1") ? "127.0.0.1" : "0.0.0.0";
  auto udp = net::UdpTransport::open(uo);
  if (!udp) {
    std::fprintf(stderr, "unison-player: %s\n", udp.error().to_string().c_str());
    return 2;
  }
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
  std::unique_ptr<coordination::Coordinator> coordinator;
  if (o.strategy == Strategy::Paper) {
    coordination::CoordParams cp;
    cp.method = method == "optimal" ? coordination::Method::Optimal : coordination::Method::Greedy;
    auto c = make_coordinator(*fset, models, cp);
    if (!c) {
      std::fprintf(stderr, "unison-player: --models: %s\n", c.error().to_string().c_str());
      return 2;
    }
    coordinator = std::move(*c);
  }
  PlayerClient client(*udp, net::Endpoint{*addr, o.port}, o, *fset, log, std::move(coordinator));
  if (auto c = client.connect(&g_stop); !c) {
    std::fprintf(stderr, "unison-player: %s\n", c.error().to_string().c_str());
    return 1;
  }
  const RunSummary s = client.run(&g_stop);
  std::fprintf(
      stderr,
      "unison-player %s %c%d: exit: %s; %s mode, %d cycles decided, %d datagrams received (%d dropped as "
      "garbage, %d server errors), %d sent\n",
      o.team.c_str(), side_char(client.world().side()), client.world().unum(), s.exit_reason.c_str(),
      s.synch ? "synch" : "real-time", s.decisions, s.datagrams, s.garbage, s.server_errors, s.sent);
  const auto& ws = client.world().stats();
  std::fprintf(stderr,
               "  world model: %d sees (%d localized, %d failed, %d solved again unseeded), %d sense_bodies, "
               "%d hears (%d team says)\n",
               ws.sees, ws.localizations, ws.localization_failures, ws.relocalizations, ws.sense_bodies,
               ws.hears, ws.heard_says);
  return 0;
}
