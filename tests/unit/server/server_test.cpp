// Server against the real rcssserver 19 recordings, over core/net's in-memory transport:
// the init sequence of fixtures/rcssserver-19/transcripts/player.txt.gz, the replies of
// golden/errors/errors.txt to every command of a connected player (E1 .043-.116), oversized and
// binary datagrams, hear / comm faults, the heterogeneous type generator and the see message.
#include "unison/server/server.hpp"
#include "unison/test_support/fixture_trace.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>

#include <fmt/core.h>
#include <unistd.h>
#include <cstdio>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "unison/logio/rcg.hpp"
#include "unison/net/memory_transport.hpp"
#include "unison/protocol/sexpr.hpp"
#include "unison/server/player_types.hpp"
#include "unison/server/sensors.hpp"

namespace unison::server {
namespace {

std::string fixture(const std::string& rel) { return std::string(UNISON_FIXTURES_DIR) + "/" + rel; }

using test_support::read_text_lines;
using test_support::unescape_bytes;

/// A server on an in-memory network, with helpers to play a client.
struct Rig {
  net::MemoryNetwork net;
  ManualClock clock;
  SteadyClock steady;
  std::unique_ptr<Server> server;
  std::vector<std::unique_ptr<net::MemoryTransport>> clients;

  /// `wall_clock`: the synch scheduler waits in real time (its timeouts); else a manual clock.
  explicit Rig(const Options& o, bool wall_clock = false) {
    auto port = net.open("127.0.0.1", 6000);
    EXPECT_TRUE(port);
    server = std::make_unique<Server>(
        o, std::unique_ptr<net::Transport>(std::move(*port)),
        [this]() -> Expected<std::unique_ptr<net::Transport>> {
          auto t = net.open();
          if (!t) return unexpected(t.error());
          return std::unique_ptr<net::Transport>(std::move(*t));
        },
        wall_clock ? static_cast<const Clock&>(steady) : static_cast<const Clock&>(clock));
  }
  /// A client socket that sent `init`; returns its index.
  std::size_t connect(const std::string& init) {
    auto t = net.open();
    EXPECT_TRUE(t);
    clients.push_back(std::move(*t));
    (void)clients.back()->send(net::Endpoint{"127.0.0.1", 6000}, init + std::string(1, '\0'));
    server->poll();
    return clients.size() - 1;
  }
  /// Puts the match into play_on (the clock runs).
  void match_play_on() { server->match().change_mode(PlayMode::PlayOn); }
  std::vector<net::Datagram> drain(std::size_t i) {
    std::vector<net::Datagram> out;
    while (auto d = clients[i]->try_receive()) out.push_back(std::move(*d));
    return out;
  }
};

/// "(a 1)(b -0.5)" -> "(a N)(b N)": every value before a ')' replaced, to compare layouts.
std::string numbers_out(const std::string& text) {
  std::string out;
  std::size_t last_space = std::string::npos;
  for (char c : text) {
    if (c == ' ') last_space = out.size();
    if (c == ')' && last_space != std::string::npos) {
      out.resize(last_space + 1);
      out += 'N';
      last_space = std::string::npos;
    }
    if (c == '(') last_space = std::string::npos;
    out += c;
  }
  return out;
}

bool is_digits(std::string_view s) {
  return !s.empty() && std::all_of(s.begin(), s.end(), [](char c) { return c >= '0' && c <= '9'; });
}

Options default_options() {
  Options o;
  o.server.game_logging = false;
  o.server.text_logging = false;
  o.mini.seed = 1;
  return o;
}

bool periodic(std::string_view s) {
  return s.starts_with("(sense_body") || s.starts_with("(see ") || s.starts_with("(hear ") ||
         s.starts_with("(think)") || s.starts_with("(fullstate");
}

// ---------------------------------------------------------------- init sequence

TEST(Server, InitSequenceMatchesTheRealServerTranscript) {
  const auto lines = read_text_lines(fixture("rcssserver-19/transcripts/player.txt.gz"));
  ASSERT_GT(lines.size(), 30u);
  std::vector<std::string> real;  // server datagrams up to (ok synch_see)
  std::string client_init;
  for (const auto& l : lines) {
    const auto p = l.find("] ");
    if (p == std::string::npos) continue;
    if (l.starts_with("C> ") && client_init.empty()) client_init = l.substr(p + 2);
    if (!l.starts_with("S> ")) continue;
    real.push_back(l.substr(p + 2));
    if (real.back() == "(ok synch_see)") break;
  }
  ASSERT_EQ(real.size(), 22u);
  // Run with the recording server's parameters (its server_param / player_param).
  Options o = default_options();
  auto sp = protocol::parse_server_param(real[1]);
  auto pp = protocol::parse_player_param(real[2]);
  ASSERT_TRUE(sp) << sp.error().message;
  ASSERT_TRUE(pp) << pp.error().message;
  o.server = sp->params;
  o.player = pp->params;
  Rig rig(o);
  // Ten teammates first, so that the transcript's client becomes HELIOS_A 11.
  for (int i = 0; i < 10; ++i) rig.connect("(init HELIOS_A (version 18))");
  const std::size_t me = rig.connect(client_init);
  auto got = rig.drain(me);
  ASSERT_EQ(got.size(), 22u);
  int identical = 0, same_fields = 0;
  for (std::size_t i = 0; i < got.size(); ++i) {
    ASSERT_FALSE(got[i].data.empty());
    EXPECT_EQ(got[i].data.back(), '\0') << "datagram " << i << " is not NUL-terminated";
    const std::string text = got[i].data.substr(0, got[i].data.size() - 1);
    EXPECT_NE(got[i].from.port, 6000) << "replies come from the client's own port";
    if (i < 4 || i == 21) {
      // init reply, server_param, player_param, player_type 0, ok synch_see: byte for byte
      EXPECT_EQ(text, real[i]) << "datagram " << i;
      identical += text == real[i] ? 1 : 0;
    } else {
      // random types: the same fields in the same order; only the seeded values differ
      const std::string a = numbers_out(text);
      const std::string b = numbers_out(real[i]);
      EXPECT_EQ(a, b) << "player_type " << i - 3;
      same_fields += a == b ? 1 : 0;
    }
  }
  std::printf(
      "[ init ] %d datagrams byte-identical (init, server_param, player_param, player_type 0, ok synch_see), "
      "%d random player_types with identical fields\n",
      identical, same_fields);

  // The first sense_body of the transcript (cycle 0, before any command).
  std::string first_sense;
  for (const auto& l : lines)
    if (l.starts_with("S> ") && l.find("(sense_body 0") != std::string::npos) {
      first_sense = l.substr(l.find("] ") + 2);
      break;
    }
  rig.server->send_sensors(true);
  auto cycle = rig.drain(me);
  ASSERT_GE(cycle.size(), 2u);
  EXPECT_EQ(std::string(protocol::truncate_at_nul(cycle.front().data)), first_sense);
  EXPECT_EQ(std::string(protocol::truncate_at_nul(cycle.back().data)), "(think)");
}

// ---------------------------------------------------------------- errors.txt replay

struct Probe {
  std::string label;
  std::string bytes;
  bool to_init_port = false;
  std::vector<std::string> replies;  // non-periodic replies on the sender's socket
};

std::vector<Probe> connected_player_probes() {
  std::istringstream in(test_support::read_text(fixture("rcssserver-19/golden/errors/errors.txt.gz")));
  std::vector<Probe> probes;
  std::string line;
  bool active = false;
  while (std::getline(in, line)) {
    if (line.starts_with("### ")) {
      active = false;
      const std::string prefix = "### E1_player_default_server.";
      if (line.starts_with(prefix) && line.size() > prefix.size() + 4 &&
          is_digits(line.substr(prefix.size(), 3))) {
        const int n = std::stoi(line.substr(prefix.size(), 3));
        if (n >= 43 && n <= 116) {
          probes.push_back(Probe{line.substr(prefix.size()), {}, false, {}});
          active = true;
        }
      }
      continue;
    }
    if (!active) continue;
    if (line.starts_with("SEND from=A1 ")) {
      probes.back().to_init_port = line.find("to=127.0.0.1:6000 ") != std::string::npos;
      probes.back().bytes = unescape_bytes(line.substr(line.find("bytes=") + 6));
    } else if (line.starts_with("RECV on=A1 from=")) {
      std::string b = unescape_bytes(line.substr(line.find("bytes=") + 6));
      if (!b.empty() && b.back() == '\0') b.pop_back();
      if (!periodic(b)) probes.back().replies.push_back(b);
    }
  }
  return probes;
}

TEST(Server, ConnectedPlayerCommandsGetTheRealServersReplies) {
  const auto probes = connected_player_probes();
  ASSERT_GE(probes.size(), 70u);
  Rig rig(default_options());
  const std::size_t a1 = rig.connect("(init TeamA (version 18))");
  rig.connect("(init TeamB (version 18))");
  auto init = rig.drain(a1);
  ASSERT_FALSE(init.empty());
  const net::Endpoint own = init.front().from;
  int matched = 0;
  for (const Probe& p : probes) {
    (void)rig.clients[a1]->send(p.to_init_port ? net::Endpoint{"127.0.0.1", 6000} : own, p.bytes);
    rig.server->poll();
    std::vector<std::string> replies;
    for (const auto& d : rig.drain(a1)) {
      const std::string s(protocol::truncate_at_nul(d.data));
      if (!periodic(s)) replies.push_back(s);
      EXPECT_EQ(d.from, own) << p.label << ": replies come from the player's own port";
    }
    EXPECT_EQ(replies, p.replies) << "probe " << p.label << " sent '" << p.bytes << "'";
    matched += replies == p.replies ? 1 : 0;
    for (int i = 0; i < 3; ++i) rig.server->step();  // the recording's 0.3 s windows: 3 cycles
  }
  std::printf(
      "[ errors.txt ] %d of %zu connected-player probes (E1 .043-.116) answered exactly like rcssserver 19\n",
      matched, probes.size());
}

TEST(Server, OversizedAndBinaryDatagramsAreDroppedAndCounted) {
  Rig rig(default_options());
  const std::size_t a = rig.connect("(init TeamA (version 18))");
  const net::Endpoint own = rig.drain(a).front().from;
  // The real server crashes on >= 8192 bytes without a NUL (SPEC §0.1); we drop them.
  for (std::size_t n : {8193u, 9000u, 20000u}) (void)rig.clients[a]->send(own, std::string(n, 'x'));
  (void)rig.clients[a]->send(own, std::string("(dash 100)\x01\x02\xff", 13));
  (void)rig.clients[a]->send(net::Endpoint{"127.0.0.1", 6000}, std::string(10000, '('));
  (void)rig.clients[a]->send(net::Endpoint{"127.0.0.1", 6000}, std::string("\x80\x81(init X)", 10));
  rig.server->poll();
  EXPECT_EQ(rig.server->stats().dropped_oversized, 4u);
  EXPECT_EQ(rig.server->stats().dropped_binary, 2u);
  EXPECT_TRUE(rig.drain(a).empty());
  // An 8192-byte datagram with a NUL inside is still read (the buffer size is 8192).
  std::string ok = "(turn 10)";
  ok.push_back('\0');
  ok.resize(8192, 'x');
  (void)rig.clients[a]->send(own, ok);
  rig.server->poll();
  EXPECT_EQ(rig.server->match().players().front().counts.turn, 1);
  // The match goes on.
  for (int i = 0; i < 5; ++i) rig.server->step();
  EXPECT_EQ(rig.server->stats().steps, 5u);
}

// ---------------------------------------------------------------- hear and faults

TEST(Server, SayIsHeardByTeammatesOpponentsAndSelf) {
  Rig rig(default_options());
  const std::size_t a1 = rig.connect("(init TeamA (version 18))");
  const std::size_t a2 = rig.connect("(init TeamA (version 18))");
  const std::size_t b1 = rig.connect("(init TeamB (version 18))");
  const net::Endpoint own = rig.drain(a1).front().from;
  rig.drain(a2);
  rig.drain(b1);
  (void)rig.clients[a1]->send(own, std::string("(say \"hello\")", 13) + '\0');
  rig.server->poll();
  rig.server->step();
  rig.server->send_sensors(false);
  auto hears = [&](std::size_t i) {
    std::vector<std::string> h;
    for (const auto& d : rig.drain(i)) {
      const std::string s(protocol::truncate_at_nul(d.data));
      if (s.starts_with("(hear ")) h.push_back(s);
    }
    return h;
  };
  const auto self = hears(a1), mate = hears(a2), opp = hears(b1);
  ASSERT_EQ(self.size(), 1u);
  EXPECT_EQ(self[0], "(hear 0 self \"hello\")");
  ASSERT_EQ(mate.size(), 1u);
  // players start off the pitch at (-3u, -37): A2 hears A1 from the right (x = -3 > -6), 0 deg
  EXPECT_TRUE(mate[0].starts_with("(hear 0 ") && mate[0].ends_with(" our 1 \"hello\")")) << mate[0];
  ASSERT_EQ(opp.size(), 1u);
  EXPECT_TRUE(opp[0].starts_with("(hear 0 ") && opp[0].ends_with(" opp \"hello\")")) << opp[0];
}

TEST(Server, CommDropLosesEverySayAtProbabilityOne) {
  Options o = default_options();
  o.mini.comm_drop = 1.0;
  Rig rig(o);
  const std::size_t a1 = rig.connect("(init TeamA (version 18))");
  const std::size_t a2 = rig.connect("(init TeamA (version 18))");
  const net::Endpoint own = rig.drain(a1).front().from;
  rig.drain(a2);
  for (int i = 0; i < 10; ++i) {
    (void)rig.clients[a1]->send(own, std::string("(say \"x\")") + '\0');
    rig.server->poll();
    rig.server->step();
    rig.server->send_sensors(false);
  }
  int heard = 0;
  for (const auto& d : rig.drain(a2)) heard += d.data.starts_with("(hear") ? 1 : 0;
  EXPECT_EQ(heard, 0);
  EXPECT_EQ(rig.server->stats().says, 10u);
  EXPECT_EQ(rig.server->stats().says_dropped, 10u);
}

TEST(Server, SynchModeWaitsForDoneAndGivesUpASilentClient) {
  Options o = default_options();
  o.server.synch_mode = true;
  o.mini.synch_timeout_ms = 20;
  o.mini.synch_max_misses = 3;
  o.mini.before_kick_off_step_ms = 0;
  Rig rig(o, true);
  const std::size_t a = rig.connect("(init TeamA (version 18))");
  const std::size_t b = rig.connect("(init TeamB (version 18))");
  const net::Endpoint own_a = rig.drain(a).front().from;
  rig.drain(b);
  auto cycle = [&] {
    (void)rig.clients[a]->send(own_a, std::string("(turn 1)(done)") + '\0');  // A answers, B is silent
    rig.server->run_synch_cycle();
  };
  for (int i = 0; i < 3; ++i) cycle();
  EXPECT_EQ(rig.server->stats().synch_timeouts, 3u);
  EXPECT_EQ(rig.server->stats().clients_gone, 1u);
  EXPECT_EQ(rig.server->connected_players(), 1);
  const auto before = rig.server->stats().synch_timeouts;
  const auto t0 = std::chrono::steady_clock::now();
  for (int i = 0; i < 5; ++i) cycle();
  const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_EQ(rig.server->stats().synch_timeouts, before) << "no more waiting for the given-up client";
  // Each cycle got sense_body ... (think), and the commands ran at the end of the cycle.
  int thinks = 0;
  for (const auto& d : rig.drain(a)) thinks += d.data.starts_with("(think)") ? 1 : 0;
  EXPECT_EQ(thinks, 8);
  EXPECT_EQ(rig.server->match().player(PlayerId{Side::Left, 1})->counts.turn, 8);
  std::printf("[ synch ] 3 timed-out cycles then the silent client is given up; 5 more cycles in %.1f ms\n",
              ms);
}

TEST(Server, CommBreakdownsAreScheduledLoggedAndSilenceTeammates) {
  const auto dir =
      std::filesystem::temp_directory_path() / fmt::format("unison_server_faults_{}", ::getpid());
  std::filesystem::remove_all(dir);
  Options o = default_options();
  o.server.game_logging = true;
  o.server.game_log_dir = dir.string();
  o.server.game_log_dated = false;
  o.mini.comm_breakdown_every = 2.0;  // every 20 cycles
  o.mini.comm_breakdown_max = 1.0;    // lasting up to 10 cycles
  Rig rig(o);
  ASSERT_TRUE(rig.server->open_logs(std::chrono::system_clock::now()));
  const std::size_t a1 = rig.connect("(init TeamA (version 18))");
  const std::size_t a2 = rig.connect("(init TeamA (version 18))");
  const std::size_t b1 = rig.connect("(init TeamB (version 18))");
  const net::Endpoint own = rig.drain(a1).front().from;
  rig.match_play_on();
  int mate_heard_in = 0, opp_heard_in = 0, mate_heard_out = 0, says_in = 0;
  for (int i = 0; i < 200; ++i) {
    (void)rig.clients[a1]->send(own, std::string("(say \"x\")") + '\0');
    rig.server->poll();
    rig.server->step();
    const Cycle t = rig.server->match().time();
    bool in = false;
    for (const auto& b : rig.server->breakdowns()) in = in || (t >= b.start && t < b.end);
    rig.server->send_sensors(false);
    auto heard = [&](std::size_t c) {
      int n = 0;
      for (const auto& d : rig.drain(c))
        n += d.data.starts_with("(hear") && d.data.find(" referee ") == std::string::npos ? 1 : 0;
      return n;
    };
    const int m = heard(a2), op = heard(b1);
    rig.drain(a1);
    if (in) {
      ++says_in;
      mate_heard_in += m;
      opp_heard_in += op;
    } else {
      mate_heard_out += m;
    }
  }
  const auto& bds = rig.server->breakdowns();
  ASSERT_GE(bds.size(), 9u);
  for (const auto& b : bds) EXPECT_LE(b.end - b.start, 10);
  EXPECT_EQ(mate_heard_in, 0);
  EXPECT_EQ(opp_heard_in, says_in);
  EXPECT_GT(mate_heard_out, 100);
  auto path = rig.server->close_logs();
  ASSERT_TRUE(path) << path.error().message;
  struct Msgs : logio::RcgVisitor {
    int breakdowns = 0;
    void on_msg(const protocol::MsgRecord& r, std::size_t) override {
      breakdowns += r.text.starts_with("(comm_breakdown ") ? 1 : 0;
    }
  } msgs;
  ASSERT_TRUE(logio::read_rcg(*path, msgs));
  EXPECT_EQ(msgs.breakdowns, static_cast<int>(bds.size()));
  std::printf(
      "[ faults ] %zu breakdowns in 200 cycles, all logged as (msg ...); %d says inside: teammates heard 0, "
      "opponents %d; %d teammate hears outside\n",
      bds.size(), says_in, opp_heard_in, mate_heard_out);
  std::filesystem::remove_all(dir);
}

TEST(Server, SeeTimingFollowsViewWidthAndProtocolVersion) {
  Rig rig(default_options());  // real-time mode
  const std::size_t v15n = rig.connect("(init TeamA (version 15))");
  const std::size_t v15w = rig.connect("(init TeamA (version 15))");
  const std::size_t v18n = rig.connect("(init TeamB (version 18))");
  const std::size_t v18x = rig.connect("(init TeamB (version 18))");
  const auto own = [&](std::size_t i) { return rig.drain(i).front().from; };
  const net::Endpoint e15w = own(v15w), e18x = own(v18x);
  own(v15n);
  own(v18n);
  (void)rig.clients[v15w]->send(e15w, std::string("(change_view wide)") + '\0');
  (void)rig.clients[v18x]->send(e18x, std::string("(change_view narrow)") + '\0');
  rig.server->poll();
  for (std::size_t i : {v15n, v15w, v18n, v18x}) rig.drain(i);
  std::map<std::size_t, int> sees, bodies;
  std::string v15_body;
  for (int t = 0; t < 30; ++t) {
    rig.server->send_sensors(false);
    rig.server->step();
    for (std::size_t i : {v15n, v15w, v18n, v18x})
      for (const auto& d : rig.drain(i)) {
        sees[i] += d.data.starts_with("(see ") ? 1 : 0;
        if (d.data.starts_with("(sense_body ")) {
          ++bodies[i];
          if (i == v15n) v15_body = std::string(protocol::truncate_at_nul(d.data));
        }
      }
  }
  // 30 cycles of 100 ms: async v15 normal every 150 ms -> 20, wide 300 ms -> 10;
  // v18 synch_see normal every 2 steps -> 15, narrow every step -> 30.
  EXPECT_EQ(sees[v15n], 20);
  EXPECT_EQ(sees[v15w], 10);
  EXPECT_EQ(sees[v18n], 15);
  EXPECT_EQ(sees[v18x], 30);
  for (std::size_t i : {v15n, v15w, v18n, v18x}) EXPECT_EQ(bodies[i], 30);
  // v15 sense_body: no v18 change_focus / focus_point
  EXPECT_EQ(v15_body.find("change_focus"), std::string::npos) << v15_body;
  EXPECT_EQ(v15_body.find("focus_point"), std::string::npos) << v15_body;
  EXPECT_NE(v15_body.find("(foul (charged 0) (card none))"), std::string::npos) << v15_body;
}

TEST(Server, GameLogVersion5And6) {
  for (int version : {5, 6}) {
    const auto dir =
        std::filesystem::temp_directory_path() / fmt::format("unison_server_rcg{}_{}", version, ::getpid());
    std::filesystem::remove_all(dir);
    Options o = default_options();
    o.server.game_logging = true;
    o.server.text_logging = true;
    o.server.game_log_version = version;
    o.server.game_log_dir = o.server.text_log_dir = dir.string();
    o.server.game_log_dated = o.server.text_log_dated = false;
    Rig rig(o);
    ASSERT_TRUE(rig.server->open_logs(std::chrono::system_clock::now()));
    rig.connect("(init TeamA (version 18))");
    rig.connect("(init TeamB (version 18))");
    rig.match_play_on();
    for (int i = 0; i < 20; ++i) rig.server->step();
    auto path = rig.server->close_logs();
    ASSERT_TRUE(path) << path.error().message;
    EXPECT_EQ(std::filesystem::path(*path).filename().string(), "TeamA_0-vs-TeamB_0.rcg");
    struct V : logio::RcgVisitor {
      int shows = 0;
      bool fp = false, capacity = true;
      void on_show(const protocol::ShowRecord& r, std::size_t) override {
        ++shows;
        for (const auto& p : r.players) {
          fp = fp || p.focus_point.has_value();
          capacity = capacity && p.capacity.has_value();
        }
      }
    } v;
    auto sum = logio::read_rcg(*path, v);
    ASSERT_TRUE(sum) << sum.error().message;
    EXPECT_EQ(sum->version, version);
    EXPECT_EQ(v.shows, 20);
    EXPECT_EQ(v.fp, version == 6) << "(fp ...) only in version 6";
    EXPECT_TRUE(v.capacity);
    EXPECT_TRUE(std::filesystem::exists(dir / "TeamA_0-vs-TeamB_0.rcl"));
    std::filesystem::remove_all(dir);
  }
}

TEST(Server, MonitorGetsParamsThenShowsLikeTheRealServer) {
  std::istringstream in(test_support::read_text(fixture("rcssserver-19/monitor/monitor-v5.txt.gz")));
  std::vector<std::string> real;
  for (std::string l; std::getline(in, l);)
    if (l.starts_with("S> ")) real.push_back(l.substr(l.find("] ") + 2));
  ASSERT_GE(real.size(), 21u);
  Options o = default_options();
  auto sp = protocol::parse_server_param(real[0]);
  ASSERT_TRUE(sp) << sp.error().message;
  o.server = sp->params;
  auto pp = protocol::parse_player_param(real[1]);
  ASSERT_TRUE(pp) << pp.error().message;
  o.player = pp->params;
  Rig rig(o);
  rig.connect("(init HELIOS_A (version 18))");
  rig.connect("(init HELIOS_B (version 18))");
  const std::size_t mon = rig.connect("(dispinit version 5)");
  auto got = rig.drain(mon);
  ASSERT_EQ(got.size(), 20u);  // no init reply: server_param, player_param, 18 player_type
  EXPECT_NE(got[0].from.port, 6000);
  EXPECT_EQ(std::string(protocol::truncate_at_nul(got[0].data)),
            real[0]);  // monitor server_param, byte for byte
  EXPECT_EQ(std::string(protocol::truncate_at_nul(got[1].data)), real[1]);
  EXPECT_EQ(std::string(protocol::truncate_at_nul(got[2].data)), real[2]);  // player_type 0
  rig.match_play_on();
  rig.server->step();
  auto shows = rig.drain(mon);
  ASSERT_EQ(shows.size(), 1u);
  const std::string ours(protocol::truncate_at_nul(shows[0].data));
  auto parsed = protocol::parse_show(ours);
  ASSERT_TRUE(parsed) << parsed.error().message;
  auto real_show = protocol::parse_show(real[20]);
  ASSERT_TRUE(real_show) << real_show.error().message;
  EXPECT_TRUE(parsed->playmode.has_value());
  ASSERT_TRUE(parsed->teams.has_value());
  EXPECT_EQ(parsed->teams->left, "HELIOS_A");
  ASSERT_EQ(parsed->players.size(), 2u);
  // the same optional parts as the real v5 show: (fp ..), capacity, 12 counts
  const auto& a = parsed->players[0];
  const auto& b = real_show->players[0];
  EXPECT_EQ(a.focus_point.has_value(), b.focus_point.has_value());
  EXPECT_EQ(a.capacity.has_value(), b.capacity.has_value());
  EXPECT_EQ(a.counts.change_focus.has_value(), b.counts.change_focus.has_value());
  // (dispstart) kicks off a match waiting before kick-off
  Rig rig2(default_options());
  rig2.connect("(init A (version 18))");
  const std::size_t m2 = rig2.connect("(dispinit version 4)");
  const net::Endpoint mon_port = rig2.drain(m2).front().from;
  (void)rig2.clients[m2]->send(mon_port, std::string("(dispstart)") + '\0');
  rig2.server->poll();
  EXPECT_EQ(rig2.server->match().mode(), PlayMode::KickOffLeft);
}

// The monitor's (dispcard SIDE UNUM yellow|red) (Stadium::yellowCard / redCard): everyone hears
// yellow_card_l_1; the second yellow adds red_card_l_1 and sends the player off (Player::discard):
// its client is closed (no more sensors), the show marks it RED_CARD | DISCARD at (-3, -37), and
// its reconnect is refused with rcssserver's "(error red_carded_player)".
TEST(Server, MonitorCardsSendAPlayerOffAndRefuseItsReconnect) {
  Rig rig(default_options());
  const std::size_t a = rig.connect("(init A (version 18))");
  const std::size_t b = rig.connect("(init A (version 18))");
  const std::size_t mon = rig.connect("(dispinit version 5)");
  const net::Endpoint mon_port = rig.drain(mon).front().from;
  const net::Endpoint a_port = rig.drain(a).front().from;
  rig.drain(b);
  auto card = [&](const std::string& c) {
    (void)rig.clients[mon]->send(mon_port, "(dispcard 1 1 " + c + ")" + std::string(1, '\0'));
    rig.server->poll();
  };
  auto heard = [&](std::size_t i) {
    std::vector<std::string> out;
    for (const auto& d : rig.drain(i)) {
      const std::string t(protocol::truncate_at_nul(d.data));
      if (t.find("referee") != std::string::npos) out.push_back(t);
    }
    return out;
  };
  card("yellow");
  EXPECT_TRUE(rig.server->match().has_yellow_card({Side::Left, 1}));
  EXPECT_EQ(heard(a), (std::vector<std::string>{"(hear 0 referee yellow_card_l_1)"}));
  EXPECT_EQ(heard(b), (std::vector<std::string>{"(hear 0 referee yellow_card_l_1)"}));
  card("yellow");
  EXPECT_EQ(heard(b),
            (std::vector<std::string>{"(hear 0 referee yellow_card_l_1)", "(hear 0 referee red_card_l_1)"}));
  EXPECT_TRUE(heard(a).empty());  // closed before the referee spoke
  const PlayerState* p = rig.server->match().player({Side::Left, 1});
  ASSERT_NE(p, nullptr);
  EXPECT_FALSE(p->enabled);
  EXPECT_EQ(p->pos, (Vec2{-3.0, -37.0}));
  rig.match_play_on();
  rig.server->step();
  rig.server->send_sensors(true);
  EXPECT_TRUE(rig.drain(a).empty());
  EXPECT_FALSE(rig.drain(b).empty());
  // A command from the sent-off client changes nothing.
  (void)rig.clients[a]->send(a_port, std::string("(dash 100)") + '\0');
  rig.server->poll();
  EXPECT_EQ(rig.server->match().player({Side::Left, 1})->accel, Vec2{});
  std::optional<protocol::ShowPlayer> l1;
  for (const auto& d : rig.drain(mon)) {
    auto show = protocol::parse_show(std::string(protocol::truncate_at_nul(d.data)));
    if (!show) continue;
    for (const auto& sp : show->players)
      if (sp.id == PlayerId{Side::Left, 1}) l1 = sp;
  }
  ASSERT_TRUE(l1.has_value());
  EXPECT_EQ(l1->state, protocol::player_state::kRedCard | protocol::player_state::kDiscard);
  EXPECT_EQ(l1->x, -3.0);
  EXPECT_EQ(l1->y, -37.0);
  // Reconnecting (outside play_on) is refused.
  rig.server->match().change_mode(PlayMode::FreeKickLeft);
  const std::size_t again = rig.connect("(reconnect A 1)");
  const auto reply = rig.drain(again);
  ASSERT_EQ(reply.size(), 1u);
  EXPECT_EQ(std::string(protocol::truncate_at_nul(reply[0].data)), "(error red_carded_player)");
}

TEST(Server, OnlineCoachInitAsTheRealServer) {
  Rig rig(default_options());
  auto coach_port = rig.net.open("127.0.0.1", 6002);
  ASSERT_TRUE(coach_port);
  rig.server->set_coach_port(std::unique_ptr<net::Transport>(std::move(*coach_port)));
  auto coach = rig.net.open();
  ASSERT_TRUE(coach);
  auto ask = [&](const std::string& text) {
    (void)(*coach)->send(net::Endpoint{"127.0.0.1", 6002}, text + std::string(1, '\0'));
    rig.server->poll();
    auto d = (*coach)->try_receive();
    return d ? std::string(protocol::truncate_at_nul(d->data)) : std::string("<none>");
  };
  EXPECT_EQ(ask("(init TeamA (version 18))"), "(error no_such_team)");  // errors.txt E1.018
  rig.connect("(init TeamA (version 18))");
  (void)(*coach)->send(net::Endpoint{"127.0.0.1", 6002}, std::string("(init TeamA (version 18))") + '\0');
  rig.server->poll();
  std::vector<net::Datagram> got;
  while (auto d = (*coach)->try_receive()) got.push_back(std::move(*d));
  ASSERT_EQ(got.size(), 21u);  // (init l ok), server_param, player_param, 18 player types (E1.119)
  EXPECT_EQ(std::string(protocol::truncate_at_nul(got[0].data)), "(init l ok)");
  EXPECT_NE(got[0].from.port, 6002) << "the coach is answered from its own port";
  EXPECT_TRUE(got[1].data.starts_with("(server_param "));
  EXPECT_TRUE(got[20].data.starts_with("(player_type (id 17)"));
  // A second coach for TeamA from another socket (E1.120; the first coach's own address is
  // answered only_init_allowed_on_init_port, as the trainer in E2b.051).
  auto coach2 = rig.net.open();
  ASSERT_TRUE(coach2);
  (void)(*coach2)->send(net::Endpoint{"127.0.0.1", 6002}, std::string("(init TeamA (version 18))") + '\0');
  rig.server->poll();
  auto d2 = (*coach2)->try_receive();
  ASSERT_TRUE(d2);
  EXPECT_EQ(std::string(protocol::truncate_at_nul(d2->data)), "(error already_have_coach)");
  EXPECT_EQ(ask("(init TeamA (version 18))"), "(error only_init_allowed_on_init_port)");
}

// ---------------------------------------------------------------- player types

TEST(PlayerTypes, GeneratedTypesObeyRcssserversTradeOffsLikeTheRecordedOnes) {
  const ServerParams sp;
  const PlayerParams pp;
  // The recorded types satisfy the trade-offs the generator implements...
  const auto lines = read_text_lines(fixture("rcssserver-19/transcripts/player.txt.gz"));
  std::vector<PlayerType> recorded;
  for (const auto& l : lines)
    if (auto p = l.find("(player_type "); p != std::string::npos)
      if (auto t = protocol::parse_player_type(l.substr(p)); t && t->type.id > 0) recorded.push_back(t->type);
  ASSERT_EQ(recorded.size(), 17u);
  const auto types = generate_player_types(sp, pp, 1234);
  ASSERT_EQ(types.size(), 18u);
  EXPECT_EQ(types[0], PlayerType::default_type(sp));
  auto check = [&](const PlayerType& t, const char* what) {
    const double d_dpr = t.dash_power_rate - sp.dash_power_rate;
    EXPECT_NEAR(t.stamina_inc_max, sp.stamina_inc_max + d_dpr * pp.new_stamina_inc_max_delta_factor, 1e-3)
        << what;
    EXPECT_GE(d_dpr, pp.new_dash_power_rate_delta_min - 1e-9) << what;
    EXPECT_LE(d_dpr, pp.new_dash_power_rate_delta_max + 1e-9) << what;
    const double d_decay = t.player_decay - sp.player_decay;
    EXPECT_NEAR(t.inertia_moment, sp.inertia_moment + d_decay * pp.inertia_moment_delta_factor, 1e-3) << what;
    EXPECT_NEAR(t.kick_rand, sp.kick_rand + (t.kickable_margin - sp.kickable_margin), 1e-5) << what;
    const double d_extra = t.extra_stamina - sp.extra_stamina;
    EXPECT_NEAR(t.effort_max, 1.0 + d_extra * pp.effort_max_delta_factor, 1e-5) << what;
    EXPECT_NEAR(t.effort_min, sp.effort_min + d_extra * pp.effort_min_delta_factor, 1e-5) << what;
    const double top = sp.max_dash_power * t.dash_power_rate * t.effort_max / (1.0 - t.player_decay);
    EXPECT_GE(top, sp.player_speed_max_min - 1e-4) << what;
    EXPECT_LE(top, sp.player_speed_max + 1e-4) << what;
  };
  for (const auto& t : recorded) check(t, "recorded");
  for (std::size_t i = 1; i < types.size(); ++i) check(types[i], "generated");
  // ... and the table is a pure function of the seed.
  EXPECT_EQ(generate_player_types(sp, pp, 1234), types);
  EXPECT_NE(generate_player_types(sp, pp, 1235), types);
  std::printf(
      "[ player types ] 17 recorded and 17 generated types checked against the 6 trade-off relations\n");
}

// ---------------------------------------------------------------- see

TEST(Sensors, SeeOfLandmarksMatchesTheTranscript) {
  // Transcript: HELIOS_A 11 after (move -15 0), body 0, wide view, ball at the centre.
  const std::string real =
      "(see 0 ((f c) 15 0 0 0) ((f c t) 37.3 -66 0 0) ((f c b) 37.3 66) ((f r t) 75.9 -27) ((f r b) 75.9 27) "
      "((f g r b) 68 6) ((g r) 67.4 0) ((f g r t) 68 -6) ((f p r b) 54.6 22) ((f p r c) 50.9 0) ((f p r t) "
      "54.6 -22) "
      "((f t 0) 41.7 -69) ((f t r 10) 46.5 -57) ((f t r 20) 52.5 -48) ((f t r 30) 59.7 -41) ((f t r 40) 67.4 "
      "-35) "
      "((f t r 50) 75.9 -31) ((f t l 10) 39.3 -83) ((f b 0) 41.7 69) ((f b r 10) 46.5 57) ((f b r 20) 52.5 "
      "48) "
      "((f b r 30) 59.7 41) ((f b r 40) 67.4 35) ((f b r 50) 75.9 31) ((f b l 10) 39.3 83) ((f r 0) 72.2 0) "
      "((f r t 10) 73 -8) ((f r t 20) 75.2 -15) ((f r t 30) 78.3 -22) ((f r b 10) 73 8) ((f r b 20) 75.2 15) "
      "((f r b 30) 78.3 22) ((b) 14.9 0 0 0) ((p \"HELIOS_B\") 66.7 0) ((l r) 67.4 90))";
  auto want = protocol::parse_see(real);
  ASSERT_TRUE(want) << want.error().message;
  SeededRng rng(3);
  Match m(ServerParams{}, rng);
  PlayerState& p = m.add_player(PlayerId{Side::Left, 11}, false);
  p.pos = Vec2{-15.0, 0.0};
  p.body = Angle{};
  SensorState s;
  s.version = 18;
  s.synch_see = true;
  s.width = ViewWidth::Wide;
  const protocol::See got = make_see(m, p, s, rng);
  int compared = 0;
  for (const auto& w : want->objects) {
    if (w.name.kind == protocol::ObjectKind::Player) continue;  // the other 21 are not placed here
    const auto it = std::find_if(got.objects.begin(), got.objects.end(),
                                 [&](const protocol::SeenObject& o) { return o.name == w.name; });
    ASSERT_NE(it, got.objects.end()) << "missing " << w.name.id;
    EXPECT_NEAR(*it->dist, *w.dist, 1e-9) << w.name.id;  // printed alike: 6 significant digits
    EXPECT_EQ(it->dir, w.dir) << w.name.id;
    if (*w.dist <= 20.0) {
      EXPECT_EQ(it->dist_chg.has_value(), w.dist_chg.has_value()) << w.name.id;
    }
    ++compared;
  }
  // Nothing seen that the real server did not show (same flags in the cone).
  int extra = 0;
  for (const auto& o : got.objects)
    if (o.name.kind != protocol::ObjectKind::Player &&
        std::none_of(want->objects.begin(), want->objects.end(),
                     [&](const auto& w) { return w.name == o.name; }))
      ++extra;
  EXPECT_EQ(extra, 0);
  std::printf("[ see ] %d landmarks/ball/line of a real v18 see reproduced (dist and dir exact), %d extra\n",
              compared, extra);
}

TEST(Sensors, GaussianSeeIsUnbiasedAndScalesWithDistance) {
  SeededRng rng(5);
  Match m(ServerParams{}, rng);
  PlayerState& p = m.add_player(PlayerId{Side::Left, 1}, false);
  p.pos = Vec2{-30.0, 0.0};
  m.ball().pos = Vec2{0.0, 0.0};  // 30 m straight ahead
  SensorState s;
  s.gaussian = true;
  double sum = 0.0, sum2 = 0.0;
  const int n = 4000;
  for (int i = 0; i < n; ++i) {
    const auto see = make_see(m, p, s, rng);
    for (const auto& o : see.objects)
      if (o.name.kind == protocol::ObjectKind::Ball) {
        sum += *o.dist;
        sum2 += *o.dist * *o.dist;
      }
  }
  const double mean = sum / n, sd = std::sqrt(sum2 / n - mean * mean);
  // sigma = d*dist_noise_rate + f*focus_dist_noise_rate = 30*0.0125 + 30*0.0125 = 0.75 (focus at the head)
  EXPECT_NEAR(mean, 30.0, 0.05);
  EXPECT_NEAR(sd, 0.75, 0.05);
  std::printf("[ gaussian see ] ball at 30 m: mean %.3f m, sd %.3f m over %d sees (expected 30, 0.75)\n",
              mean, sd, n);
}

TEST(Server, LogStemIsRcssserversNaming) {
  SeededRng rng(1);
  Match m(ServerParams{}, rng);
  m.team(Side::Left).name = "HELIOS_A";
  m.team(Side::Right).name = "HELIOS_B";
  m.team(Side::Left).score = 2;
  m.team(Side::Right).score = 1;
  ServerParams sp;
  const auto t = std::chrono::system_clock::now();
  const std::string dated = log_stem(sp, t, m, false);
  EXPECT_EQ(dated.size(), 15 + std::string("HELIOS_A_2-vs-HELIOS_B_1").size()) << dated;
  EXPECT_TRUE(is_digits(dated.substr(0, 14))) << dated;
  EXPECT_EQ(dated.substr(14), "-HELIOS_A_2-vs-HELIOS_B_1");
  sp.game_log_dated = false;
  EXPECT_EQ(log_stem(sp, t, m, false), "HELIOS_A_2-vs-HELIOS_B_1");
  sp.game_log_fixed = true;
  sp.game_log_fixed_name = "fixed";
  EXPECT_EQ(log_stem(sp, t, m, false), "fixed");
}

}  // namespace
}  // namespace unison::server
