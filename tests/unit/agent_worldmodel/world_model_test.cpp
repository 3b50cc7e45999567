#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>

#include "replay.hpp"

namespace unison {
namespace {

const std::string kFix = std::string(UNISON_FIXTURES_DIR) + "/rcssserver-19/";

struct ReplayCounts {
  int server = 0, client = 0, garbage = 0, used = 0;
};

/// Feeds a relay transcript ("S> [c=.. t=..] datagram" / "C> [...] datagram") to a world model.
ReplayCounts replay_transcript(const std::string& path, WorldModel& wm) {
  ReplayCounts c;
  for (const auto& line : testing::read_lines(path)) {
    if (line.size() < 4 || line[0] == '#') continue;
    const auto close = line.find("] ");
    if (close == std::string::npos) continue;
    const std::string_view dgram = std::string_view(line).substr(close + 2);
    if (line.rfind("S> ", 0) == 0) {
      ++c.server;
      auto m = protocol::parse_server_message(dgram, 18);
      if (!m) {
        ++c.garbage;
        continue;
      }
      if (wm.update(*m)) ++c.used;
    } else if (line.rfind("C> ", 0) == 0) {
      ++c.client;
      auto [body, neck] = testing::body_and_neck(dgram);
      wm.on_commands_sent(body, neck);
    }
  }
  return c;
}

TEST(WorldModelTranscript, EveryDatagramOfThePlayerAndGoalieTranscripts) {
  for (const auto& [file, goalie, unum] :
       {std::tuple{"player.txt.gz", false, 11}, std::tuple{"goalie.txt.gz", true, 1}}) {
    WorldModel wm;
    wm.set_team_name("HELIOS_A");
    wm.set_identity(Side::Left, unum, goalie);
    const auto c = replay_transcript(kFix + "transcripts/" + file, wm);
    std::printf(
        "%s: %d server datagrams (%d used by the world model, %d unparsed), %d client datagrams; "
        "sees %d sense_bodies %d hears %d; localized %d/%d; players tracked now %zu (created %d dropped %d); "
        "mode %s score %d-%d; self (%.2f, %.2f) body %.1f\n",
        file, c.server, c.used, c.garbage, c.client, wm.stats().sees, wm.stats().sense_bodies,
        wm.stats().hears, wm.stats().localizations, wm.stats().sees, wm.players().size(),
        wm.stats().players_created, wm.stats().players_dropped,
        std::string(to_string(wm.play_mode())).c_str(), wm.our_score(), wm.opp_score(), wm.self().state.pos.x,
        wm.self().state.pos.y, wm.self().state.body.deg());
    EXPECT_GT(c.server, 1000);
    EXPECT_GT(wm.stats().sees, 100);
    EXPECT_EQ(wm.unum(), unum);
    EXPECT_GT(wm.stats().localizations, wm.stats().sees * 9 / 10);
    EXPECT_EQ(wm.play_mode(), PlayMode::PlayOn);
    EXPECT_TRUE(wm.ball().known);
    EXPECT_GT(wm.players().size(), 3u);
  }
}

TEST(WorldModelTranscript, TruncatedAndGarbageDatagramsAreDropped) {
  WorldModel wm;
  wm.set_team_name("HELIOS_A");
  int dropped = 0, fed = 0;
  for (const auto& line : testing::read_lines(kFix + "transcripts/player.txt.gz")) {
    if (line.rfind("S> ", 0) != 0) continue;
    const auto close = line.find("] ");
    const std::string d = line.substr(close + 2);
    for (std::size_t cut : {d.size() / 2, d.size() / 3, d.size() - 1}) {
      auto m = protocol::parse_server_message(std::string_view(d).substr(0, cut), 18);
      ++fed;
      if (!m) {
        ++dropped;
        continue;
      }
      wm.update(*m);
    }
  }
  for (std::string g : {"", "(", ")", "(see", "(see 1 ((b) nan nan))", "(sense_body x)", "\x01\x02garbage"}) {
    ++fed;
    if (auto m = protocol::parse_server_message(g, 18))
      wm.update(*m);
    else
      ++dropped;
  }
  std::printf("truncated/garbage datagrams fed %d, refused by the parser %d; model still at time %d\n", fed,
              dropped, wm.time());
  EXPECT_GT(dropped, fed / 2);
}

struct Truth {
  Vec2 pos;
  double body = 0, neck = 0;
  Vec2 ball, ball_vel;
};

struct ErrStats {
  std::vector<double> self, body, ball, ball_near, ball_vel;
  static double mean(const std::vector<double>& v) {
    double s = 0;
    for (double x : v) s += x;
    return v.empty() ? 0 : s / static_cast<double>(v.size());
  }
  static double p95(std::vector<double> v) {
    if (v.empty()) return 0;
    std::sort(v.begin(), v.end());
    return v[std::min(v.size() - 1, static_cast<std::size_t>(0.95 * static_cast<double>(v.size())))];
  }
};

/// Replays one player of a golden sensors run: its S> lines (from `server_file`) and its C> lines
/// (from `client_file`, queued by cycle), measuring the estimates against l1's fullstate.
ErrStats replay_golden(const std::string& run, const std::string& who, Side side, Unum unum, bool gaussian,
                       int version) {
  const auto main_lines = testing::read_lines(kFix + "golden/sensors/" + run + ".txt.gz");
  const auto other_lines = who == "l1"
                               ? std::vector<std::string>{}
                               : testing::read_lines(kFix + "golden/sensors/" + run + "_others.txt.gz");
  std::map<Cycle, std::map<std::pair<char, int>, Truth>> truth;
  std::deque<std::pair<Cycle, std::string>> cmds;
  const std::string s_tag = "S> " + who + " ", c_tag = " " + who + " ";
  for (const auto& l : main_lines) {
    if (l.rfind("S> l1 (fullstate", 0) == 0) {
      auto m = protocol::parse_server_message(std::string_view(l).substr(6), version);
      if (!m) continue;
      const auto& fs = std::get<protocol::Fullstate>(*m);
      for (const auto& p : fs.players) {
        Truth t{{p.x, p.y}, p.body, p.neck, {fs.ball_x, fs.ball_y}, {fs.ball_vx, fs.ball_vy}};
        truth[fs.time][{side_char(p.side), p.unum}] = t;
      }
    } else if (l.rfind("C> ", 0) == 0) {
      const auto sp1 = l.find(' ', 3);
      const auto sp2 = l.find(' ', sp1 + 1);
      if (l.substr(sp1, sp2 - sp1 + 1) == c_tag)
        cmds.emplace_back(std::stoi(l.substr(3, sp1 - 3)), l.substr(sp2 + 1));
    }
  }
  WorldModelConfig cfg;
  cfg.protocol_version = version;
  cfg.gaussian_see = gaussian;
  WorldModel wm(cfg);
  wm.set_team_name(side == Side::Left ? "GoldL" : "GoldR");
  wm.set_identity(side, unum, false);
  ErrStats st;
  for (const auto& l : (who == "l1" ? main_lines : other_lines)) {
    if (l.rfind(s_tag, 0) != 0) continue;
    auto m = protocol::parse_server_message(std::string_view(l).substr(s_tag.size()), version);
    if (!m) continue;
    if (std::holds_alternative<protocol::Think>(*m)) {
      std::optional<std::string> last;
      while (!cmds.empty() && cmds.front().first <= wm.time()) {
        last = cmds.front().second;
        cmds.pop_front();
      }
      if (last) {
        auto [b, n] = testing::body_and_neck(*last);
        wm.on_commands_sent(b, n);
      }
      continue;
    }
    wm.update(*m);
    if (!std::holds_alternative<protocol::See>(*m)) continue;
    const auto tt = truth.find(wm.time());
    if (tt == truth.end()) continue;
    const auto me = tt->second.find({side_char(side), unum});
    if (me == tt->second.end() || !wm.self().localized) continue;
    const Truth& t = me->second;
    st.self.push_back(wm.self().state.pos.dist(t.pos));
    st.body.push_back(std::fabs(Angle::normalize_deg(wm.self().state.body.deg() - t.body)));
    const auto& b = wm.ball();
    if (b.known && b.pos_age <= 3) st.ball.push_back(b.state.pos.dist(t.ball));
    if (b.known && b.pos_age <= 3 && b.seen_dist && *b.seen_dist <= 20.0)
      st.ball_near.push_back(b.state.pos.dist(t.ball));
    if (b.known && b.vel_age == 0) st.ball_vel.push_back(b.state.vel.dist(t.ball_vel));
    if (std::getenv("WM_DEBUG"))
      std::printf(
          "DBG %s t=%d self err %.2f est (%.2f,%.2f) true (%.2f,%.2f) | ball age %d err %.2f est (%.2f,%.2f) "
          "true (%.2f,%.2f) vel est (%.2f,%.2f) true (%.2f,%.2f) sig %.2f\n",
          who.c_str(), wm.time(), st.self.back(), wm.self().state.pos.x, wm.self().state.pos.y, t.pos.x,
          t.pos.y, b.pos_age, b.state.pos.dist(t.ball), b.state.pos.x, b.state.pos.y, t.ball.x, t.ball.y,
          b.state.vel.x, b.state.vel.y, t.ball_vel.x, t.ball_vel.y, b.pos_sigma);
  }
  return st;
}

TEST(WorldModelGolden, SelfAndBallErrorsAgainstFullstate) {
  struct Case {
    const char* run;
    const char* who;
    Side side;
    Unum unum;
    bool gaussian;
    int version;
  };
  for (const Case& c : {Case{"sensors_v18", "l1", Side::Left, 1, false, 18},
                        Case{"sensors_v19_quantize", "l1", Side::Left, 1, false, 19},
                        Case{"sensors_v19_gaussian", "l1", Side::Left, 1, true, 19},
                        Case{"sensors_v18", "r2", Side::Right, 2, false, 18},
                        Case{"sensors_v19_gaussian", "r2", Side::Right, 2, true, 19}}) {
    const ErrStats st = replay_golden(c.run, c.who, c.side, c.unum, c.gaussian, c.version);
    std::printf(
        "%-22s %s: sees %zu self pos err mean %.3f p95 %.3f m, body err mean %.2f deg; ball (seen <= 3 "
        "cycles) %zu: err mean %.3f p95 %.3f m (within 20 m: %zu, mean %.3f m); ball vel measured %zu: err "
        "mean %.3f m/cycle\n",
        c.run, c.who, st.self.size(), ErrStats::mean(st.self), ErrStats::p95(st.self),
        ErrStats::mean(st.body), st.ball.size(), ErrStats::mean(st.ball), ErrStats::p95(st.ball),
        st.ball_near.size(), ErrStats::mean(st.ball_near), st.ball_vel.size(), ErrStats::mean(st.ball_vel));
    ASSERT_GT(st.self.size(), 150u);
    EXPECT_LT(ErrStats::mean(st.self), 0.25);
    EXPECT_LT(ErrStats::p95(st.self), 0.6);
    EXPECT_LT(ErrStats::mean(st.body), 2.0);
    // Far balls carry the server's distance quantization (+-5 % of the distance): the goal of
    // 0.5 m is checked for balls seen within 20 m; the velocity goal for the observer l1.
    if (!st.ball_near.empty()) {
      EXPECT_LT(ErrStats::mean(st.ball_near), 0.5);
    }
    if (!st.ball_vel.empty() && std::string(c.who) == "l1") {
      EXPECT_LT(ErrStats::mean(st.ball_vel), 0.1);
    }
  }
}

}  // namespace
}  // namespace unison
