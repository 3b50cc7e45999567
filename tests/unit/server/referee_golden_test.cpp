// Replays the scenarios of fixtures/rcssserver-19/golden/referee on a Match (core/sim physics,
// noise off as in the recordings, all default referee rules) with the same trainer and player
// commands in the harness's lockstep order, and compares every referee decision with the real
// server's text log (rcl "T,S<TAB>(referee MSG)") and every play-mode change with its game log
// (rcg "(playmode T MODE)"), plus the ball at each rcg show.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <map>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "unison/protocol/client_messages.hpp"
#include "unison/server/match.hpp"
#include "unison/server/options.hpp"
#include "unison/server/referee.hpp"
#include "unison/test_support/fixture_trace.hpp"

namespace unison::server {
namespace {

const std::string kDir = std::string(UNISON_FIXTURES_DIR) + "/rcssserver-19/golden/referee/";

using test_support::read_text_lines;

std::vector<std::string> tokens(const std::string& s) {
  std::string t = s;
  for (char& c : t)
    if (c == '(' || c == ')') c = ' ';
  std::istringstream in(t);
  std::vector<std::string> out;
  for (std::string w; in >> w;) out.push_back(w);
  return out;
}

struct Logged {
  Cycle time;
  int stoppage;
  std::string what;
  bool operator==(const Logged&) const = default;
};
std::string show(const std::vector<Logged>& v) {
  std::string s;
  for (const auto& e : v)
    s += std::to_string(e.time) + "," + std::to_string(e.stoppage) + " " + e.what + "\n";
  return s;
}

/// One recorded scenario, replayed.
struct Replay {
  std::vector<Logged> referee;    ///< our events (heard ones: what the rcl has)
  std::vector<Logged> playmodes;  ///< our play mode after each step, on change (stoppage unused)
  std::map<Cycle, Vec2> ball;     ///< our ball after each step that ended at time T (last one)
  int steps = 0;
};

Replay replay(const std::string& scenario, int pre_steps) {
  const auto lines = read_text_lines(kDir + scenario + ".txt.gz");
  EXPECT_FALSE(lines.empty()) << scenario;
  Options opt;
  std::map<std::string, PlayerId> ids;
  std::map<std::string, bool> goalie;
  for (const auto& l : lines) {
    if (l.rfind("# SERVER_CMD ", 0) == 0) {
      std::istringstream in(l.substr(13));
      for (std::string w; in >> w;) {
        const auto eq = w.find('=');
        if (eq == std::string::npos) continue;
        const auto r = set_option(opt, w.substr(0, eq), w.substr(eq + 1), "SERVER_CMD");
        EXPECT_TRUE(r.has_value()) << w;
      }
    }
    if (l.rfind("# CLIENTS ", 0) == 0) {
      // "l1=(init GoldL (version 18) (goalie)), l2=..."
      for (const char* tag : {"l1", "l2", "l3", "r1", "r2", "r3"}) {
        const auto at = l.find(std::string(tag) + "=(init");
        if (at == std::string::npos) continue;
        const auto end = l.find("))", at);
        const std::string init = l.substr(at, end - at + 2);
        ids[tag] = PlayerId{tag[0] == 'l' ? Side::Left : Side::Right, static_cast<Unum>(tag[1] - '0')};
        goalie[tag] = init.find("(goalie)") != std::string::npos;
      }
    }
  }
  SeededRng rng(7);
  Match m(opt.server, rng);
  m.add_default_rules();
  m.team(Side::Left).name = "GoldL";
  m.team(Side::Right).name = "GoldR";
  for (const auto& [tag, id] : ids) m.add_player(id, goalie[tag]);
  for (int i = 0; i < pre_steps; ++i) m.step();
  m.take_events();

  Replay out;
  PlayMode logged = m.mode();
  auto collect = [&] {
    for (const auto& e : m.take_events())
      if (e.heard) out.referee.push_back({e.time, e.stoppage, e.message});
  };
  auto trainer = [&](const std::string& cmd) {
    const auto t = tokens(cmd);
    if (t.empty()) return;
    if (t[0] == "move" && t.size() >= 4 && t[1] == "ball") {
      const double x = std::stod(t[2]), y = std::stod(t[3]);
      m.place_ball({x, y});
      if (t.size() >= 7) m.ball().vel = Vec2{std::stod(t[5]), std::stod(t[6])};
    } else if (t[0] == "move" && t.size() >= 6 && t[1] == "player") {
      const PlayerId id{t[2] == "GoldL" ? Side::Left : Side::Right, static_cast<Unum>(std::stoi(t[3]))};
      PlayerState* p = m.player(id);
      ASSERT_NE(p, nullptr) << cmd;
      p->pos = Vec2{std::stod(t[4]), std::stod(t[5])};
      if (t.size() >= 7) p->body = Angle::deg(std::stod(t[6]));
      if (t.size() >= 9) p->vel = Vec2{std::stod(t[7]), std::stod(t[8])};
      m.resolve_collisions();  // Stadium::movePlayer
    } else if (t[0] == "change_mode" && t.size() >= 2) {
      const auto pm = play_mode_from_string(t[1]);
      ASSERT_TRUE(pm.has_value()) << cmd;
      m.change_mode(*pm);
    } else if (t[0] == "start") {
      m.kick_off(m.kick_off_side());
    }
  };
  auto player = [&](const std::string& tag, const std::string& datagram) {
    const auto it = ids.find(tag);
    ASSERT_NE(it, ids.end()) << tag;
    auto cmds = protocol::parse_player_commands(datagram, 18);
    ASSERT_TRUE(cmds.has_value()) << datagram;
    for (const auto& c : *cmds) {
      std::visit(
          [&](const auto& x) {
            using T = std::decay_t<decltype(x)>;
            if constexpr (std::is_same_v<T, Dash> || std::is_same_v<T, Turn> || std::is_same_v<T, Kick> ||
                          std::is_same_v<T, Tackle> || std::is_same_v<T, Catch> || std::is_same_v<T, Move>) {
              const auto res = m.apply_command(it->second, BodyCommand{x});
              if constexpr (std::is_same_v<T, Move>) {
                if (res.move && res.move->moved && m.mode() == PlayMode::BeforeKickOff)
                  m.resolve_collisions();
              }
            } else if constexpr (std::is_same_v<T, TurnNeck>) {
              m.apply_command(it->second, x);
            } else if constexpr (std::is_same_v<T, protocol::Bye>) {
              m.disable_player(it->second);
            }
          },
          c);
    }
  };

  bool begun = false;
  for (const auto& l : lines) {
    if (l.rfind("# BEGIN scenario", 0) == 0) begun = true;
    if (!begun || l.rfind("C> ", 0) != 0) continue;
    // "C> <cycle> <client> <datagram>"
    const auto a = l.find(' ', 3);
    const auto b = l.find(' ', a + 1);
    const std::string tag = l.substr(a + 1, b - a - 1);
    const std::string dg = l.substr(b + 1);
    if (tag == "t") {
      if (dg == "(done)" || dg == "(eye off)(done)") {
        collect();
        m.step();  // the lockstep cycle ends: the server simulates one step
        ++out.steps;
        collect();
        // rcssserver's game log has no line for a step that ends before a kick-off (the half
        // time step), so the before_kick_off of half time is never logged.
        if (m.mode() != logged && m.mode() != PlayMode::BeforeKickOff) {
          out.playmodes.push_back({m.time(), 0, std::string(to_string(m.mode()))});
          logged = m.mode();
        }
        out.ball[m.time()] = m.ball().pos;
      } else if (dg != "(look)" && dg != "(eye on)" && dg != "(ear on)" && dg.rfind("(init", 0) != 0) {
        trainer(dg);
      }
    } else {
      player(tag, dg);
    }
  }
  return out;
}

struct Recorded {
  std::vector<Logged> referee;
  std::vector<Logged> playmodes;
  std::map<Cycle, Vec2> ball;  ///< last (show T ...) ball position per T
};

Recorded recorded(const std::string& scenario) {
  Recorded r;
  for (const auto& l : read_text_lines(kDir + "logs/" + scenario + ".rcl.gz")) {
    const auto tab = l.find('\t');
    const auto ref = l.find("(referee ");
    if (tab == std::string::npos || ref != tab + 1) continue;
    const auto comma = l.find(',');
    r.referee.push_back({std::stoi(l.substr(0, comma)), std::stoi(l.substr(comma + 1, tab - comma - 1)),
                         l.substr(ref + 9, l.size() - ref - 10)});
  }
  for (const auto& l : read_text_lines(kDir + "logs/" + scenario + ".rcg.gz")) {
    if (l.rfind("(playmode ", 0) == 0) {
      const auto t = tokens(l);
      r.playmodes.push_back({std::stoi(t[1]), 0, t[2]});
    } else if (l.rfind("(show ", 0) == 0) {
      const auto at = l.find("((b) ");
      std::istringstream in(l.substr(at + 5));
      double x = 0, y = 0;
      in >> x >> y;
      r.ball[std::stoi(tokens(l)[1])] = Vec2{x, y};
    }
  }
  return r;
}

struct Case {
  const char* name;
  int steps_checked_ball;  ///< how many rcg shows must agree on the ball (all when -1)
};

class RefereeGolden : public ::testing::TestWithParam<const char*> {};

TEST_P(RefereeGolden, DecisionsAndPlayModesMatchRcssserver) {
  const std::string name = GetParam();
  const Recorded want = recorded(name);
  ASSERT_FALSE(want.referee.empty()) << name;
  // The first referee line is stamped with the before-kick-off steps the real server ran while
  // the clients connected (0,10 or 0,11) plus the scripted steps before it: run as many first.
  int pre = want.referee.front().time == 0 ? want.referee.front().stoppage : 0;
  {
    bool begun = false;
    int dones = 0;
    for (const auto& l : read_text_lines(kDir + name + ".txt.gz")) {
      if (l.rfind("# BEGIN scenario", 0) == 0) begun = true;
      if (!begun || l.rfind("C> ", 0) != 0 || l.find(" t ") == std::string::npos) continue;
      if (l.find("(change_mode") != std::string::npos || l.find("(start)") != std::string::npos) break;
      if (l.find("(done)") != std::string::npos) ++dones;
    }
    pre -= dones;
  }
  ASSERT_GE(pre, 0);
  const Replay got = replay(name, pre);
  EXPECT_EQ(show(got.referee), show(want.referee)) << name << ": referee messages (time,stoppage message)";
  // The rcg's playmode lines; ours are the modes after each step, so a mode set and left inside
  // one step (drop_ball -> play_on) is not seen, as in the rcg.
  EXPECT_EQ(show(got.playmodes), show(want.playmodes)) << name << ": rcg playmode lines";
  int ball_checked = 0, ball_bad = 0;
  for (const auto& [t, b] : want.ball) {
    const auto it = got.ball.find(t);
    if (it == got.ball.end()) continue;
    ++ball_checked;
    if (it->second.dist(b) > 2e-4) {
      ++ball_bad;
      ADD_FAILURE() << name << " ball at " << t << ": ours (" << it->second.x << "," << it->second.y
                    << ") rcg (" << b.x << "," << b.y << ")";
      if (ball_bad > 3) break;
    }
  }
  std::printf(
      "referee golden %-26s %zu referee messages, %zu playmode lines, %d ball positions compared (%d "
      "steps)\n",
      name.c_str(), want.referee.size(), want.playmodes.size(), ball_checked, got.steps);
}

INSTANTIATE_TEST_SUITE_P(Scenarios, RefereeGolden,
                         ::testing::Values("kick_in", "corner_kick", "goal_kick", "goal_l", "goal_r",
                                           "offside", "back_pass", "free_kick_fault", "catch_fault",
                                           "goalie_catch_free_kick", "drop_ball_setplay_timeout",
                                           "kickoff_start", "half_time_time_over",
                                           "out_untouched_touchline"));

}  // namespace
}  // namespace unison::server
