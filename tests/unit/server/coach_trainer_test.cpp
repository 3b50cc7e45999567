// The trainer (port 6001), the online coach (6002) and their substitution rules, against the real
// rcssserver 19 recordings of golden/errors/errors.txt: the runs E2a (trainer init quirks) and
// E2b (every trainer command with bad and borderline arguments) are replayed datagram by
// datagram against our Server over core/net's MemoryNetwork, and so are the online-coach probes
// of E1 (the whole run is replayed so that the state matches; only the coach probes are
// compared). Per probe, every non-periodic datagram each socket received must equal the recorded
// one, with three normalizations: the simulation time inside replies (the recordings ran in real
// time, the replay steps 3 cycles per probe), the contents of server_param/player_param/
// player_type (checked by the protocol tests), and (ok look) bodies in E1 (its players moved with
// noise). Then unit tests of the coach view, the ball position, the substitution book and the
// synch-mode handshake of trainer and coach.
#include <gtest/gtest.h>
#include <sstream>

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <functional>
#include <limits>
#include <map>
#include <regex>
#include <set>
#include <string>
#include <vector>

#include "unison/net/memory_transport.hpp"
#include "unison/protocol/sexpr.hpp"
#include "unison/server/coach_view.hpp"
#include "unison/server/options.hpp"
#include "unison/server/server.hpp"
#include "unison/server/substitution.hpp"
#include "unison/test_support/fixture_trace.hpp"
#include "unison/test_support/server_replay.hpp"

namespace unison::server {
namespace {

using test_support::port_of;
using test_support::transcript_field;
using test_support::unescape_bytes;

/// A socket bound at `port` (0: the next ephemeral one).
std::unique_ptr<net::MemoryTransport> open_at(net::MemoryNetwork& net, std::uint16_t port = 0) {
  auto t = net.open("127.0.0.1", port);
  EXPECT_TRUE(t);
  return std::move(*t);
}

struct Recv {
  std::string on;
  int port = 0;
  std::string bytes;
};
struct Probe {
  std::string label, from;
  int to_port = 0;
  std::string payload;
  bool payload_cut = false;  ///< the file shows only the first 600 bytes
  std::vector<Recv> recvs;
};
struct RecordedRun {
  std::string name, cmd;
  std::vector<Probe> probes;
};

std::vector<RecordedRun> load_runs() {
  std::istringstream in(test_support::read_text(std::string(UNISON_FIXTURES_DIR) +
                                                "/rcssserver-19/golden/errors/errors.txt.gz"));
  std::vector<RecordedRun> runs;
  std::string line;
  static const std::regex other(R"(^  \((?:other socket|late/unsolicited on) (\S+) from port (\d+)\) (.*)$)");
  while (std::getline(in, line)) {
    if (line.starts_with("RUN ")) {
      runs.push_back(RecordedRun{line.substr(4), {}, {}});
    } else if (line.starts_with("SERVER_CMD ") && !runs.empty()) {
      runs.back().cmd = line.substr(11);
    } else if (line.starts_with("### ") && !runs.empty()) {
      runs.back().probes.push_back(Probe{line.substr(4), {}, 0, {}, false, {}});
    } else if (runs.empty() || runs.back().probes.empty()) {
      continue;
    } else if (line.starts_with("SEND ")) {
      Probe& p = runs.back().probes.back();
      p.from = transcript_field(line, "from");
      p.to_port = port_of(transcript_field(line, "to"));
      p.payload = unescape_bytes(line.substr(line.find("bytes=") + 6));
      p.payload_cut = line.find("more bytes]") != std::string::npos;
    } else if (line.starts_with("RECV on=") && line.find(" from=") != std::string::npos) {
      std::string b = unescape_bytes(line.substr(line.find("bytes=") + 6));
      while (!b.empty() && b.back() == '\0') b.pop_back();
      runs.back().probes.back().recvs.push_back(
          Recv{transcript_field(line, "on"), port_of(transcript_field(line, "from")), b});
    } else if (std::smatch m; std::regex_match(line, m, other)) {
      std::string b = unescape_bytes(m[3].str());
      while (!b.empty() && b.back() == '\0') b.pop_back();
      runs.back().probes.back().recvs.push_back(Recv{m[1].str(), std::atoi(m[2].str().c_str()), b});
    }
  }
  return runs;
}

/// Options from a recorded SERVER_CMD line (quotes stripped), logging off, a fixed seed.
/// The recorded server's options (test_support::golden_server_options), with the mini server's
/// own waiting defaults: these probes run in real time.
Options options_of(const std::string& cmd) {
  auto o = test_support::golden_server_options(cmd);
  EXPECT_TRUE(o) << cmd;
  Options opt = o ? *o : Options{};
  opt.mini.synch_timeout_ms = Options{}.mini.synch_timeout_ms;
  opt.mini.before_kick_off_step_ms = Options{}.mini.before_kick_off_step_ms;
  return opt;
}

bool periodic(std::string_view d) {
  for (std::string_view k : {"(sense_body ", "(see ", "(see_global ", "(fullstate ", "(think)"})
    if (d.starts_with(k)) return true;
  return false;
}

/// Masks what legitimately differs between a real-time recording and the stepped replay.
std::string normalize(const std::string& d, bool mask_look_body) {
  if (d.starts_with("(server_param ")) return "(server_param ...)";
  if (d.starts_with("(player_param ")) return "(player_param ...)";
  if (d.starts_with("(player_type ")) return d.substr(0, d.find(')') + 1) + "...";
  static const std::regex times(R"(^\((ok look|ok check_ball|hear referee|hear) (-?\d+))");
  std::string out = std::regex_replace(d, times, "($1 T", std::regex_constants::format_first_only);
  if (mask_look_body && out.starts_with("(ok look T")) return "(ok look T ...)";
  return out;
}

struct Replay {
  net::MemoryNetwork net;
  ManualClock clock;
  std::unique_ptr<Server> server;
  std::map<std::string, std::unique_ptr<net::MemoryTransport>> sockets;
  std::map<std::string, int> dedicated;  ///< socket -> the server port that answered it last (ours)

  explicit Replay(const Options& o) {
    server = std::make_unique<Server>(
        o, open_at(net, 6000),
        [this]() -> Expected<std::unique_ptr<net::Transport>> {
          auto t = net.open();
          if (!t) return unexpected(t.error());
          return std::unique_ptr<net::Transport>(std::move(*t));
        },
        clock);
    server->set_trainer_port(open_at(net, 6001));
    server->set_coach_port(open_at(net, 6002));
  }
  net::MemoryTransport& socket(const std::string& name) {
    auto& s = sockets[name];
    if (!s) s = open_at(net);
    return *s;
  }
  /// Every datagram that arrived since the last call, per socket, periodic ones left out.
  std::map<std::string, std::vector<Recv>> collect() {
    std::map<std::string, std::vector<Recv>> got;
    for (auto& [name, s] : sockets)
      while (auto d = s->try_receive()) {
        const int port = d->from.port;
        if (port != 6000 && port != 6001 && port != 6002) dedicated[name] = port;
        std::string b(protocol::truncate_at_nul(d->data));
        if (!periodic(b)) got[name].push_back(Recv{name, port, b});
      }
    return got;
  }
};

struct Tally {
  int probes = 0, datagrams = 0, skipped = 0;
  std::vector<std::string> mismatches;
};

/// Replays one run; `compare(label)` says which probes are compared.
Tally replay_run(const RecordedRun& run, const std::function<bool(const Probe&)>& compare,
                 bool mask_look_body) {
  Tally t;
  Replay r(options_of(run.cmd));
  for (const Probe& p : run.probes) {
    if (p.from.empty()) continue;
    net::MemoryTransport& s = r.socket(p.from);
    int to = p.to_port;
    const bool well_known = to == 6000 || to == 6001 || to == 6002;
    if (!well_known) {
      auto it = r.dedicated.find(p.from);
      if (it == r.dedicated.end()) {
        ++t.skipped;
        continue;
      }
      to = it->second;
    }
    std::string payload = p.payload;
    if (p.payload_cut) payload.resize(9000, ' ');  // the oversized probes: length matters only
    (void)s.send(net::Endpoint{"127.0.0.1", static_cast<std::uint16_t>(to)}, payload);
    r.server->poll();
    for (int i = 0; i < 3; ++i) {  // ~0.3 s of real time between probes
      r.server->send_sensors(false);
      r.server->step();
      r.server->poll();
    }
    auto got = r.collect();
    if (!compare(p)) continue;
    ++t.probes;
    std::map<std::string, std::vector<Recv>> want;
    for (const Recv& v : p.recvs)
      if (!periodic(v.bytes)) want[v.on].push_back(v);
    std::set<std::string> names;
    for (auto& [k, v] : want) names.insert(k);
    for (auto& [k, v] : got) names.insert(k);
    for (const std::string& n : names) {
      const auto& a = want[n];
      const auto& b = got[n];
      const std::size_t k = std::max(a.size(), b.size());
      for (std::size_t i = 0; i < k; ++i) {
        const std::string wa = i < a.size() ? normalize(a[i].bytes, mask_look_body) : "<nothing>";
        const std::string gb = i < b.size() ? normalize(b[i].bytes, mask_look_body) : "<nothing>";
        ++t.datagrams;
        bool ok = wa == gb;
        if (ok && i < a.size() && i < b.size()) {
          // Answered from the well-known port or from a dedicated one, as recorded.
          const bool wk_a = a[i].port == 6000 || a[i].port == 6001 || a[i].port == 6002;
          const bool wk_b = b[i].port == 6000 || b[i].port == 6001 || b[i].port == 6002;
          ok = wk_a == wk_b && (!wk_a || a[i].port == b[i].port);
        }
        if (!ok)
          t.mismatches.push_back(run.name + " " + p.label + " on " + n + ": want [" + wa.substr(0, 160) +
                                 "] got [" + gb.substr(0, 160) + "]");
      }
    }
  }
  return t;
}

const RecordedRun* find_run(const std::vector<RecordedRun>& runs, std::string_view name) {
  for (const RecordedRun& r : runs)
    if (r.name == name) return &r;
  return nullptr;
}

TEST(Trainer, ErrorsReplayOfTrainerRunsMatchesRcssserver) {
  const auto runs = load_runs();
  for (const char* name : {"E2a_trainer_init_quirks", "E2b_trainer_coach_mode"}) {
    const RecordedRun* run = find_run(runs, name);
    ASSERT_NE(run, nullptr) << name;
    const Tally t = replay_run(
        *run, [](const Probe&) { return true; }, false);
    for (const auto& m : t.mismatches) ADD_FAILURE() << m;
    std::printf("%s: %d probes replayed, %d datagrams compared, %zu mismatches, %d skipped\n", name, t.probes,
                t.datagrams, t.mismatches.size(), t.skipped);
    EXPECT_GT(t.probes, 7);
  }
}

TEST(OnlineCoach, ErrorsReplayOfCoachProbesMatchesRcssserver) {
  const auto runs = load_runs();
  const RecordedRun* run = find_run(runs, "E1_player_default_server");
  ASSERT_NE(run, nullptr);
  const Tally t = replay_run(
      *run, [](const Probe& p) { return p.label.find("online coach") != std::string::npos; }, true);
  for (const auto& m : t.mismatches) ADD_FAILURE() << m;
  std::printf("E1 online coach: %d probes replayed, %d datagrams compared, %zu mismatches, %d skipped\n",
              t.probes, t.datagrams, t.mismatches.size(), t.skipped);
  EXPECT_GE(t.probes, 20);
}

// ---------------------------------------------------------------- pieces

TEST(CoachView, BallPositionAsRcssserver) {
  const ServerParams sp;
  EXPECT_EQ(ball_position(sp, {0, 0}), BallPosition::InField);
  EXPECT_EQ(ball_position(sp, {52.5 + 0.08, 34.08}), BallPosition::InField);
  EXPECT_EQ(ball_position(sp, {53.0, 0}), BallPosition::GoalRight);
  EXPECT_EQ(ball_position(sp, {-54.5, 6.9}), BallPosition::GoalLeft);
  EXPECT_EQ(ball_position(sp, {-54.5, 7.2}), BallPosition::OutOfField);
  EXPECT_EQ(ball_position(sp, {0, 35}), BallPosition::OutOfField);
  EXPECT_EQ(ball_position(sp, {std::numeric_limits<double>::infinity(), 0}), BallPosition::OutOfField);
  EXPECT_EQ(to_string(BallPosition::GoalLeft), "goal_l");
}

TEST(CoachView, SeeGlobalMatchesTheRecordedTrainerView) {
  // golden/physics/dash_p100_d0.txt: after the trainer placed the ball at (-45,-30) and l1 at the
  // origin, the trainer saw exactly this.
  const ServerParams sp;
  SeededRng rng(1);
  Match m(sp, rng, {PlayerType::default_type(sp)});
  m.team(Side::Left).name = "GoldL";
  PlayerState& p = m.add_player(PlayerId{Side::Left, 1}, false);
  EXPECT_EQ(serialize_global_view(m, false, 18),
            "(see_global 0 ((g r) 52.5 0) ((g l) -52.5 0) ((b) 0 0 0 0) ((p \"GoldL\" 1) -3 -37 0 0 0 0))");
  m.place_ball({-45, -30});
  p.pos = {0.6, 0};
  p.vel = {0.24, 0};
  p.body = Angle::deg(-92.7);
  EXPECT_EQ(
      serialize_global_view(m, true, 18),
      "(ok look 0 ((g r) 52.5 0) ((g l) -52.5 0) ((b) -45 -30 0 0) ((p \"GoldL\" 1) 0.6 0 0.24 0 -92 0))");
  p.last.kicked = true;
  EXPECT_NE(serialize_global_view(m, false, 18).find(" -92 0 k))"), std::string::npos)
      << "see_global marks kicks";
  EXPECT_EQ(serialize_global_view(m, true, 18).find(" k)"), std::string::npos)
      << "(look) does not (v8 serializer)";
  EXPECT_EQ(serialize_global_view(m, true, 3),
            "(ok look 0 ((goal r) 52.5 0) ((goal l) -52.5 0) ((ball) -45 -30 0 0) ((player GoldL 1) 0.6 0 "
            "-92 0 0.24 0))");
}

TEST(Substitution, OnlineCoachRulesInRcssserversOrder) {
  const ServerParams sp;
  PlayerParams pp;  // subs_max 3, pt_max 1, allow_mult_default_type false
  TypeBook book;
  for (Unum u = 1; u <= 11; ++u) book.add_player(u);
  EXPECT_EQ(book.on_field(-1), 11);
  EXPECT_EQ(online_substitution_refusal(book, pp, sp, PlayMode::PlayOn, 0, 3, 2),
            "(warning cannot_sub_while_playon)");
  EXPECT_EQ(online_substitution_refusal(book, pp, sp, PlayMode::BeforeKickOff, 0, 3, 99),
            "(error out_of_range_player_type)");
  EXPECT_EQ(online_substitution_refusal(book, pp, sp, PlayMode::BeforeKickOff, 0, 12, 1),
            "(warning no_such_player)");
  EXPECT_EQ(online_substitution_refusal(book, pp, sp, PlayMode::BeforeKickOff, 0, 3, 2), std::nullopt);
  book.substitute(3, 2, 0);
  EXPECT_EQ(book.subs(), 0) << "free before the kick-off";
  EXPECT_EQ(online_substitution_refusal(book, pp, sp, PlayMode::BeforeKickOff, 0, 4, 2),
            "(warning max_of_that_type_on_field)");  // errors.txt E1.126
  EXPECT_EQ(online_substitution_refusal(book, pp, sp, PlayMode::BeforeKickOff, 0, 3, 2), std::nullopt)
      << "the same type again for the same player";
  // The first kick-off: every other player gets the lowest type still free (goalie first).
  const auto changes = book.assign_default_types(pp, sp, Unum{1});
  ASSERT_EQ(changes.size(), 9u);  // 1 -> 0 is no change of id; 2 -> 1, 4 -> 3, ...
  EXPECT_EQ(changes[0], (std::pair<Unum, int>{2, 1}));
  EXPECT_EQ(changes[1], (std::pair<Unum, int>{4, 3}));
  EXPECT_EQ(book.used(0), 1);
  // After the kick-off every substitution counts; pt_max caps the uses of a type.
  EXPECT_EQ(online_substitution_refusal(book, pp, sp, PlayMode::KickInLeft, 100, 5, 1),
            "(warning no_left_of_that_type)");
  for (int i = 0; i < 3; ++i) book.substitute(5, 12 + i, 100);
  EXPECT_EQ(book.subs(), 3);
  EXPECT_EQ(online_substitution_refusal(book, pp, sp, PlayMode::KickInLeft, 100, 5, 16),
            "(warning no_subs_left)");
  EXPECT_EQ(online_substitution_refusal(book, pp, sp, PlayMode::KickInLeft, 8000, 5, 16),
            "(warning cannot_sub_while_penalty_shootouts)");
  pp.allow_mult_default_type = true;
  TypeBook free;
  for (Unum u = 1; u <= 11; ++u) free.add_player(u);
  EXPECT_TRUE(free.assign_default_types(pp, sp, Unum{1}).empty());
}

// ---------------------------------------------------------------- synch mode handshake

struct SynchRig {
  net::MemoryNetwork net;
  SteadyClock clock;
  std::unique_ptr<Server> server;
  std::unique_ptr<net::MemoryTransport> trainer, coach, player;
  explicit SynchRig(Options o) {
    o.server.synch_mode = true;
    o.server.game_logging = false;
    o.server.text_logging = false;
    o.mini.seed = 3;
    o.mini.synch_timeout_ms = 200;
    o.mini.before_kick_off_step_ms = 0;
    server = std::make_unique<Server>(
        o, open_at(net, 6000),
        [this]() -> Expected<std::unique_ptr<net::Transport>> {
          auto t = net.open();
          if (!t) return unexpected(t.error());
          return std::unique_ptr<net::Transport>(std::move(*t));
        },
        clock);
    server->set_trainer_port(open_at(net, 6001));
    server->set_coach_port(open_at(net, 6002));
    trainer = open_at(net);
    coach = open_at(net);
    player = open_at(net);
  }
  static std::vector<net::Datagram> drain(net::MemoryTransport& t) {
    std::vector<net::Datagram> out;
    while (auto d = t.try_receive()) out.push_back(std::move(*d));
    return out;
  }
  static std::string text(const net::Datagram& d) { return std::string(protocol::truncate_at_nul(d.data)); }
};

TEST(Trainer, SynchModePlacementsAndModeChangesAsTheGoldenHarness) {
  Options o;
  o.server.coach = true;
  o.server.fullstate_l = true;
  o.server.player_rand = 0.0;  // noise off, as the golden physics runs
  SynchRig r(o);
  auto send_to = [](net::MemoryTransport& t, net::Endpoint to, const std::string& s) {
    (void)t.send(to, s + '\0');
  };
  send_to(*r.trainer, {"127.0.0.1", 6001}, "(init (version 18))");
  r.server->poll();
  auto init = SynchRig::drain(*r.trainer);
  ASSERT_FALSE(init.empty());
  EXPECT_EQ(SynchRig::text(init[0]), "(init ok)");
  EXPECT_EQ(init.size(), 21u);
  const net::Endpoint tport = init[0].from;
  auto ask = [&](const std::string& s) {
    send_to(*r.trainer, tport, s);
    r.server->poll();
    std::vector<std::string> out;
    for (auto& d : SynchRig::drain(*r.trainer)) out.push_back(SynchRig::text(d));
    return out;
  };
  EXPECT_EQ(ask("(ear on)"), std::vector<std::string>{"(ok ear on)"});
  EXPECT_EQ(ask("(eye on)"), std::vector<std::string>{"(ok eye on)"});
  send_to(*r.player, {"127.0.0.1", 6000}, "(init GoldL (version 18))");
  r.server->poll();
  auto pinit = SynchRig::drain(*r.player);
  ASSERT_FALSE(pinit.empty());
  const net::Endpoint pport = pinit[0].from;
  EXPECT_TRUE(r.server->has_trainer());
  // Setup cycle as in dash_p100_d0.txt.
  EXPECT_EQ(ask("(move (ball) -45 -30 0 0 0)"), std::vector<std::string>{"(ok move)"});
  EXPECT_EQ(ask("(move (player GoldL 1) 0 0 0 0 0)"), std::vector<std::string>{"(ok move)"});
  EXPECT_EQ(ask("(change_mode play_on)"),
            (std::vector<std::string>{"(hear referee 0 play_on)", "(ok change_mode)"}));
  auto heard = SynchRig::drain(*r.player);
  bool player_heard = false;
  for (auto& d : heard) player_heard |= SynchRig::text(d) == "(hear 0 referee play_on)";
  EXPECT_TRUE(player_heard) << "a trainer's mode change is heard at once";
  // Both are waited for: with their (done) the cycle ends without a timeout.
  send_to(*r.player, pport, "(dash 100 0)(done)");
  send_to(*r.trainer, tport, "(done)");
  r.server->run_synch_cycle();
  EXPECT_EQ(r.server->stats().synch_timeouts, 0u);
  EXPECT_EQ(r.server->match().time(), 1);
  // The next cycle's messages: see_global then (think) for the trainer; the dash moved l1.
  r.server->send_sensors(true);
  auto tmsgs = SynchRig::drain(*r.trainer);
  ASSERT_GE(tmsgs.size(), 2u);
  EXPECT_EQ(
      SynchRig::text(tmsgs[tmsgs.size() - 2]),
      "(see_global 1 ((g r) 52.5 0) ((g l) -52.5 0) ((b) -45 -30 0 0) ((p \"GoldL\" 1) 0.6 0 0.24 0 0 0))");
  EXPECT_EQ(SynchRig::text(tmsgs.back()), "(think)");
  // check_ball, team_names, recover, start
  EXPECT_EQ(ask("(check_ball)"), std::vector<std::string>{"(ok check_ball 1 in_field)"});
  EXPECT_EQ(ask("(team_names)"), std::vector<std::string>{"(ok team_names (team l GoldL))\n"});
  EXPECT_EQ(ask("(recover)"), std::vector<std::string>{"(ok recover)\n"});
  EXPECT_EQ(r.server->match().players()[0].stamina, 8000.0);
}

TEST(OnlineCoach, SubstitutionsAreBroadcastAndSeeGlobalComesEveryCycle) {
  Options o;
  SynchRig r(o);
  auto send_to = [](net::MemoryTransport& t, net::Endpoint to, const std::string& s) {
    (void)t.send(to, s + '\0');
  };
  send_to(*r.player, {"127.0.0.1", 6000}, "(init HELIOS_A (version 18))");
  r.server->poll();
  auto pinit = SynchRig::drain(*r.player);
  const net::Endpoint pport = pinit.at(0).from;
  send_to(*r.player, pport, "(clang (ver 7 8))(done)");
  r.server->run_synch_cycle();  // executes the queued clang
  SynchRig::drain(*r.player);
  send_to(*r.coach, {"127.0.0.1", 6002}, "(init HELIOS_A (version 18))");
  r.server->poll();
  auto cinit = SynchRig::drain(*r.coach);
  ASSERT_GE(cinit.size(), 22u);
  EXPECT_EQ(SynchRig::text(cinit[0]), "(init l ok)");
  EXPECT_EQ(SynchRig::text(cinit.back()), "(clang (ver (p \"HELIOS_A\" 1) 7 8))");
  const net::Endpoint cport = cinit[0].from;
  auto ask = [&](const std::string& s) {
    send_to(*r.coach, cport, s);
    r.server->poll();
    std::vector<std::string> out;
    for (auto& d : SynchRig::drain(*r.coach)) out.push_back(SynchRig::text(d));
    return out;
  };
  EXPECT_EQ(ask("(change_player_type 1 6)"),
            (std::vector<std::string>{"(change_player_type 1 6)", "(ok change_player_type 1 6)"}));
  auto p = SynchRig::drain(*r.player);
  ASSERT_EQ(p.size(), 1u);
  EXPECT_EQ(SynchRig::text(p[0]), "(change_player_type 1 6)");
  EXPECT_EQ(r.server->match().players()[0].type_id, 6);
  EXPECT_EQ(ask("(eye on)"), std::vector<std::string>{"(ok eye on)"});
  EXPECT_EQ(ask("(say (freeform \"hi\"))"), std::vector<std::string>{"(ok say)"});
  EXPECT_EQ(ask("(say hello)"), std::vector<std::string>{"(error could_not_parse_say)"});
  EXPECT_EQ(ask("(foo)"), std::vector<std::string>{"(error unknown_command)"});
  // A cycle: the coach gets see_global + (think) and is waited for; the player hears the coach.
  send_to(*r.player, pport, "(done)");
  send_to(*r.coach, cport, "(done)");
  r.server->run_synch_cycle();
  EXPECT_EQ(r.server->stats().synch_timeouts, 0u);
  r.server->send_sensors(true);
  auto c = SynchRig::drain(*r.coach);
  ASSERT_GE(c.size(), 2u);
  EXPECT_TRUE(SynchRig::text(c[c.size() - 2]).starts_with("(see_global 0 ((g r) 52.5 0)"));
  bool heard = false;
  for (auto& d : SynchRig::drain(*r.player))
    heard |= SynchRig::text(d) == "(hear 0 online_coach_left (freeform \"hi\"))";
  EXPECT_TRUE(heard);
  // A silent coach with its eye on delays the cycle until the timeout, then is given up.
  for (int i = 0; i < 3; ++i) {
    send_to(*r.player, pport, "(done)");
    r.server->run_synch_cycle();
  }
  EXPECT_GE(r.server->stats().synch_timeouts, 1u);
}

}  // namespace
}  // namespace unison::server
