// The golden scenarios of fixtures/rcssserver-19/golden/{physics,referee} replayed against our
// Server in-process (core/net MemoryNetwork, synch mode), with the recorded trainer and player
// datagrams, and compared with what the real rcssserver 19 sent.
//
// The replay (test_support::replay_on_server) follows the harness's lockstep
// (golden/physics/README.txt): every client datagram of the trace is sent in trace order; a
// trainer (done) closes a cycle: the (done)s are taken, the queued player commands run in player
// order after the trainer's placements, one step, then the next cycle's sensors. Compared, per player, from
// the setup cycle
// ("# BEGIN scenario") on:
//  - every (fullstate ...) in order: time, play mode, score, ball and every player's position,
//    velocity, body, neck, stamina, effort, recovery, capacity, the k/t markers and the receiver's
//    command counts. Both sides print 6 significant digits, so two prints of the same double may
//    differ by one unit in the 6th digit: |ours - theirs| <= 1e-5 |theirs| + 1e-6 (angles mod 360).
//  - every (hear T referee MODE) the players and the trainer heard, exactly.
// Scenarios with randomness the real server does not let us reproduce are listed in kKnown with
// the reason; they are replayed and printed but do not fail.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "unison/protocol/server_messages.hpp"
#include "unison/test_support/fixture_trace.hpp"
#include "unison/test_support/server_replay.hpp"

namespace unison::server {
namespace {

const std::string kGolden = std::string(UNISON_FIXTURES_DIR) + "/rcssserver-19/golden";

/// Scenarios that cannot match exactly, with the reason (still replayed and printed).
const std::map<std::string, std::string> kKnown = {
    {"move_before_kickoff_referee",
     "before kick-off the real referee moves players in the wrong half to a random spot (drand)"},
    {"kickoff_start", "the same random placement of a player in the opponent half before the kick-off"},
};

struct Counts {
  int fullstates = 0, values = 0, hears = 0, cycles = 0;
  std::vector<std::string> mismatches;
};

std::string fmt_mismatch(const std::string& where, const std::string& what, double want, double got) {
  char buf[256];
  std::snprintf(buf, sizeof buf, "%s: %s recorded %.6g, ours %.6g", where.c_str(), what.c_str(), want, got);
  return buf;
}

bool close(double want, double got) { return std::fabs(got - want) <= 1e-5 * std::fabs(want) + 1e-6; }
bool close_deg(double want, double got) {
  double d = std::fmod(got - want, 360.0);
  if (d > 180.0) d -= 360.0;
  if (d < -180.0) d += 360.0;
  return std::fabs(d) <= 1e-5 * std::fabs(want) + 1e-6;
}

void compare_fullstate(const protocol::Fullstate& want, const protocol::Fullstate& got,
                       const std::string& where, Counts& c) {
  auto bad = [&](const std::string& what, double w, double g) {
    if (c.mismatches.size() < 12) c.mismatches.push_back(fmt_mismatch(where, what, w, g));
  };
  ++c.fullstates;
  auto num = [&](const std::string& what, double w, double g, bool angle = false) {
    ++c.values;
    if (!(angle ? close_deg(w, g) : close(w, g))) bad(what, w, g);
  };
  num("time", want.time, got.time);
  ++c.values;
  if (want.play_mode != got.play_mode)
    if (c.mismatches.size() < 12)
      c.mismatches.push_back(where + ": pmode " + want.play_mode + " vs " + got.play_mode);
  num("score_l", want.score_left, got.score_left);
  num("score_r", want.score_right, got.score_right);
  num("ball x", want.ball_x, got.ball_x);
  num("ball y", want.ball_y, got.ball_y);
  num("ball vx", want.ball_vx, got.ball_vx);
  num("ball vy", want.ball_vy, got.ball_vy);
  for (std::size_t i = 0; i < want.counts.size() && i < got.counts.size(); ++i)
    num("count " + std::to_string(i), want.counts[i], got.counts[i]);
  num("players", static_cast<double>(want.players.size()), static_cast<double>(got.players.size()));
  for (const auto& wp : want.players) {
    const auto it = std::find_if(
        got.players.begin(), got.players.end(),
        [&](const protocol::FullstatePlayer& g) { return g.side == wp.side && g.unum == wp.unum; });
    const std::string who = std::string(1, side_char(wp.side)) + std::to_string(wp.unum) + " ";
    if (it == got.players.end()) {
      bad(who + "missing", 1, 0);
      continue;
    }
    const auto& gp = *it;
    num(who + "type", wp.type, gp.type);
    num(who + "x", wp.x, gp.x);
    num(who + "y", wp.y, gp.y);
    num(who + "vx", wp.vx, gp.vx);
    num(who + "vy", wp.vy, gp.vy);
    num(who + "body", wp.body, gp.body, true);
    num(who + "neck", wp.neck, gp.neck, true);
    num(who + "stamina", wp.stamina, gp.stamina);
    num(who + "effort", wp.effort, gp.effort);
    num(who + "recovery", wp.recovery, gp.recovery);
    num(who + "capacity", wp.capacity.value_or(0), gp.capacity.value_or(0));
    num(who + "kick marker", wp.kick, gp.kick);
    num(who + "tackle marker", wp.tackle, gp.tackle);
  }
}

struct Scenario {
  std::string name;
  Counts counts;
  std::string error;
};

Scenario replay(const std::string& path) {
  Scenario sc;
  sc.name = std::filesystem::path(path).stem().string();
  if (sc.name.ends_with(".txt")) sc.name = sc.name.substr(0, sc.name.size() - 4);
  const auto trace = test_support::read_fixture_trace(path);
  if (!trace) {
    sc.error = trace.error().to_string();
    return sc;
  }
  using test_support::TraceLine;
  const auto is_begin = [](const TraceLine& l) {
    return l.kind == TraceLine::Kind::Comment && l.text.starts_with("BEGIN scenario");
  };
  const std::string cmd = test_support::trace_server_cmd(*trace);
  if (cmd.empty()) {
    sc.error = "no SERVER_CMD";
    return sc;
  }
  // The recording: per client, the fullstates and referee hears received after "# BEGIN scenario".
  std::map<std::string, std::vector<std::string>> want_fs, want_hear;
  bool begun = false;
  for (const TraceLine& l : *trace) {
    if (is_begin(l)) begun = true;
    if (!begun || l.kind != TraceLine::Kind::FromServer) continue;
    const std::string& who = l.client;
    const std::string& msg = l.text;
    if (msg.starts_with("(fullstate ")) want_fs[who].push_back(msg);
    if (msg.starts_with("(hear ") && msg.find("referee") != std::string::npos &&
        msg.find('"') == std::string::npos)
      want_hear[who].push_back(msg);
  }

  auto opt = test_support::golden_server_options(cmd);
  if (!opt) {
    sc.error = cmd + ": " + opt.error().to_string();
    return sc;
  }
  const test_support::ServerReplay run = test_support::replay_on_server(*trace, *opt);
  sc.counts.cycles = run.cycles;
  struct Peer {
    std::vector<std::string> got_fs, got_hear;
  };
  std::map<std::string, Peer> peers;
  for (const auto& [who, msgs] : run.received) {
    Peer& p = peers[who];
    for (const test_support::ReplayedMessage& m : msgs) {
      const std::string& msg = m.text;
      // The fullstates sent after the setup cycle's step (the first recorded after BEGIN), and
      // the referee hears from BEGIN on.
      if (m.cycles_after_begin >= 1 && msg.starts_with("(fullstate ")) p.got_fs.push_back(msg);
      if (m.after_begin && msg.starts_with("(hear ") && msg.find("referee") != std::string::npos &&
          msg.find('"') == std::string::npos)
        p.got_hear.push_back(msg);
    }
  }
  const bool known = kKnown.count(sc.name) != 0;
  (void)known;
  for (auto& [who, p] : peers) {
    if (who == "t") continue;
    const auto& w = want_fs[who];
    const std::size_t n = std::min(w.size(), p.got_fs.size());
    if (w.size() > p.got_fs.size() + 1 || p.got_fs.size() > w.size() + 1)
      sc.counts.mismatches.push_back(who + ": " + std::to_string(w.size()) + " fullstates recorded, " +
                                     std::to_string(p.got_fs.size()) + " sent");
    for (std::size_t i = 0; i < n; ++i) {
      auto a = protocol::parse_server_message(w[i], 18);
      auto b = protocol::parse_server_message(p.got_fs[i], 18);
      if (!a || !b || !std::holds_alternative<protocol::Fullstate>(*a) ||
          !std::holds_alternative<protocol::Fullstate>(*b)) {
        sc.counts.mismatches.push_back(who + ": unreadable fullstate " + std::to_string(i));
        continue;
      }
      compare_fullstate(std::get<protocol::Fullstate>(*a), std::get<protocol::Fullstate>(*b),
                        who + " fullstate #" + std::to_string(i) +
                            " (T=" + std::to_string(std::get<protocol::Fullstate>(*a).time) + ")",
                        sc.counts);
    }
  }
  for (auto& [who, p] : peers) {
    const auto& w = want_hear[who];
    ++sc.counts.hears;
    if (w != p.got_hear) {
      std::string a, b;
      for (const auto& x : w) a += x + " ";
      for (const auto& x : p.got_hear) b += x + " ";
      sc.counts.mismatches.push_back(who + " referee hears: want [" + a.substr(0, 300) + "] got [" +
                                     b.substr(0, 300) + "]");
    } else {
      sc.counts.hears += static_cast<int>(w.size());
    }
  }
  return sc;
}

void run_dir(const std::string& dir) {
  std::vector<std::string> files;
  for (const auto& e : std::filesystem::directory_iterator(kGolden + "/" + dir)) {
    const std::string p = e.path().string();
    if (p.ends_with(".txt") || p.ends_with(".txt.gz"))
      if (e.path().filename().string() != "README.txt") files.push_back(p);
  }
  std::sort(files.begin(), files.end());
  ASSERT_FALSE(files.empty()) << dir;
  int exact = 0, known = 0, failed = 0, fullstates = 0, values = 0, hears = 0;
  for (const auto& f : files) {
    const Scenario sc = replay(f);
    fullstates += sc.counts.fullstates;
    values += sc.counts.values;
    hears += sc.counts.hears;
    const bool ok = sc.error.empty() && sc.counts.mismatches.empty();
    const auto k = kKnown.find(sc.name);
    std::printf("  %-40s %4d cycles %4d fullstates %6d values %3d hears: %s\n", sc.name.c_str(),
                sc.counts.cycles, sc.counts.fullstates, sc.counts.values, sc.counts.hears,
                ok ? "identical" : (k != kKnown.end() ? "known difference" : "MISMATCH"));
    if (ok) {
      ++exact;
      continue;
    }
    for (const auto& m : sc.counts.mismatches) std::printf("      %s\n", m.c_str());
    if (!sc.error.empty()) std::printf("      %s\n", sc.error.c_str());
    if (k != kKnown.end()) {
      std::printf("      (known: %s)\n", k->second.c_str());
      ++known;
    } else {
      ++failed;
      ADD_FAILURE() << dir << "/" << sc.name << " differs from the recording";
    }
  }
  std::printf(
      "golden %s: %zu scenarios, %d identical, %d known differences, %d mismatching; %d fullstates, %d "
      "values, %d referee hears compared\n",
      dir.c_str(), files.size(), exact, known, failed, fullstates, values, hears);
}

TEST(GoldenReplay, PhysicsScenariosAsTheRealServer) { run_dir("physics"); }
TEST(GoldenReplay, RefereeScenariosAsTheRealServer) { run_dir("referee"); }

}  // namespace
}  // namespace unison::server
