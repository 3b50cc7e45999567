// The integer directions that rcssserver prints with Rad2IDeg (truncation toward zero) rather than
// with rounding: the sense_body (speed S DIR) and (head_angle A), and the direction of a heard
// player's (hear T DIR our|opp ...), which is relative to the listener's BODY (not the head).
// Checked against fixtures/rcssserver-19/golden/sensors: the observer l1 gets its own (fullstate T)
// with the exact state (6 significant digits) of every player in the same cycle as its
// (sense_body T) and its (hear T ...). Our make_sense_body / hear_direction are fed the fullstate
// state and must print what the real server printed. Cases whose true value lies within
// kMargin of an integer (6-digit ground truth) are only counted.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <map>
#include <string>
#include <vector>

#include "unison/server/match.hpp"
#include "unison/server/sensors.hpp"
#include "unison/test_support/fixture_trace.hpp"

namespace unison::server {
namespace {

const std::string kDir = std::string(UNISON_FIXTURES_DIR) + "/rcssserver-19/golden/sensors/";
constexpr double kMargin = 0.01;  // [deg]

struct Full {
  Vec2 pos, vel;
  double body = 0, neck = 0;  // [deg]
};
using FullPlayers = std::map<std::pair<char, int>, Full>;

FullPlayers parse_fullstate(const std::string& msg) {
  FullPlayers out;
  for (std::size_t at = msg.find("((p "); at != std::string::npos; at = msg.find("((p ", at + 4)) {
    char side = 0;
    int unum = 0, type = 0;
    Full f;
    if (std::sscanf(msg.c_str() + at, "((p %c %d %d) %lf %lf %lf %lf %lf %lf", &side, &unum, &type, &f.pos.x,
                    &f.pos.y, &f.vel.x, &f.vel.y, &f.body, &f.neck) == 9)
      out[{side, unum}] = f;
  }
  return out;
}

double wrap_deg(double a) { return std::remainder(a, 360.0); }
bool near_integer(double a) { return std::fabs(a - std::rint(a)) < kMargin; }

struct Counts {
  int speed_dirs = 0, speed_trunc_differs = 0, heads = 0, hears = 0, hear_trunc_differs = 0, skipped = 0;
};

Counts run(const std::string& name) {
  Counts c;
  const auto lines = test_support::read_text_lines(kDir + name + ".txt.gz");
  EXPECT_FALSE(lines.empty()) << name;
  std::map<Cycle, FullPlayers> full;
  struct Body {
    double speed, dir, head;
  };
  std::map<Cycle, Body> bodies;
  struct Hear {
    Cycle t;
    double dir;
    char side;
    int unum;
  };
  std::vector<Hear> hears;
  for (const std::string& l : lines) {
    if (l.rfind("S> l1 ", 0) != 0) continue;
    const std::string msg = l.substr(6);
    int t = 0;
    if (std::sscanf(msg.c_str(), "(fullstate %d", &t) == 1) {
      full[t] = parse_fullstate(msg);
    } else if (std::sscanf(msg.c_str(), "(sense_body %d", &t) == 1) {
      const auto s = msg.find("(speed ");
      const auto h = msg.find("(head_angle ");
      Body b{};
      if (s != std::string::npos && h != std::string::npos &&
          std::sscanf(msg.c_str() + s, "(speed %lf %lf)", &b.speed, &b.dir) == 2 &&
          std::sscanf(msg.c_str() + h, "(head_angle %lf)", &b.head) == 1)
        bodies[t] = b;
    } else {
      double dir = 0;
      char who[8] = {0};
      int unum = 0;
      const int n = std::sscanf(msg.c_str(), "(hear %d %lf %7s %d", &t, &dir, who, &unum);
      // The recordings' only opponent speaker is r3 (unnamed in (hear T D opp "msg")); a
      // teammate gives its number.
      if (n == 4 && std::string(who) == "our") hears.push_back({t, dir, 'l', unum});
      if (n >= 3 && std::string(who) == "opp") hears.push_back({t, dir, 'r', 3});
    }
  }
  ServerParams sp;
  SeededRng rng(1);
  Match m(sp, rng);
  PlayerState& me = m.add_player({Side::Left, 1}, true);
  const SensorState sensor;
  for (const auto& [t, b] : bodies) {
    const auto f = full.find(t);
    if (f == full.end() || !f->second.count({'l', 1})) continue;
    const Full& s = f->second.at({'l', 1});
    me.pos = s.pos;
    me.vel = s.vel;
    me.body = Angle::deg(s.body);
    me.neck = Angle::rad(s.neck * (std::numbers::pi / 180.0));  // turn_neck's own conversion
    const protocol::SenseBody ours = make_sense_body(m, me, sensor);
    // The head angle: the recordings turn the neck to 0, +-45, +-90 only.
    EXPECT_EQ(ours.head_angle, b.head) << name << " T=" << t;
    ++c.heads;
    if (std::hypot(s.vel.x, s.vel.y) < 0.005) continue;
    const double rel = wrap_deg(std::atan2(s.vel.y, s.vel.x) * 180.0 / std::numbers::pi - s.body - s.neck);
    if (near_integer(rel)) {
      ++c.skipped;
      continue;
    }
    EXPECT_EQ(ours.speed_dir, b.dir) << name << " T=" << t << " true " << rel;
    ++c.speed_dirs;
    if (std::trunc(rel) != std::rint(rel)) ++c.speed_trunc_differs;
  }
  for (const Hear& h : hears) {
    const auto f = full.find(h.t);
    if (f == full.end() || !f->second.count({'l', 1}) || !f->second.count({h.side, h.unum})) continue;
    const Full& s = f->second.at({'l', 1});
    const Full& o = f->second.at({h.side, h.unum});
    me.pos = s.pos;
    me.body = Angle::deg(s.body);
    me.neck = Angle::rad(s.neck * (std::numbers::pi / 180.0));
    const double rel =
        wrap_deg(std::atan2(o.pos.y - s.pos.y, o.pos.x - s.pos.x) * 180.0 / std::numbers::pi - s.body);
    if (near_integer(rel)) {
      ++c.skipped;
      continue;
    }
    EXPECT_EQ(hear_direction(me, o.pos), h.dir) << name << " hear T=" << h.t << " true " << rel;
    ++c.hears;
    if (std::trunc(rel) != std::rint(rel) || std::fabs(s.neck) > 0.5) ++c.hear_trunc_differs;
  }
  std::printf(
      "%s: %d head angles, %d speed directions (%d where truncation != rounding), %d hears (%d that "
      "rounding or head-relative would get wrong), %d within %.2f deg of an integer skipped\n",
      name.c_str(), c.heads, c.speed_dirs, c.speed_trunc_differs, c.hears, c.hear_trunc_differs, c.skipped,
      kMargin);
  return c;
}

TEST(SenseBodyRounding, TruncatedLikeTheRealServer) {
  int differ = 0, hear_differ = 0;
  for (const char* r : {"sensors_v18", "sensors_v19_quantize", "sensors_v19_gaussian"}) {
    const Counts c = run(r);
    EXPECT_GE(c.heads, 500) << r;
    EXPECT_GE(c.speed_dirs, 300) << r;
    EXPECT_GE(c.hears, 10) << r;
    differ += c.speed_trunc_differs;
    hear_differ += c.hear_trunc_differs;
  }
  EXPECT_GE(differ, 100);  // the recordings do tell truncation from rounding
  EXPECT_GE(hear_differ, 10);
}

TEST(SenseBodyRounding, HeadAngleKeepsRcssserversFloatingPoint) {
  // rcssserver stores the neck in radians (moment * pi/180) and prints Rad2IDeg(neck): a 30 deg
  // neck is 29.999999999999996 deg there and printed as 29; 45 stays 45.
  ServerParams sp;
  SeededRng rng(1);
  Match m(sp, rng);
  PlayerState& me = m.add_player({Side::Left, 2}, false);
  const SensorState sensor;
  me.neck = Angle::rad(30.0 * (std::numbers::pi / 180.0));
  EXPECT_EQ(make_sense_body(m, me, sensor).head_angle, 29.0);
  me.neck = Angle::rad(45.0 * (std::numbers::pi / 180.0));
  EXPECT_EQ(make_sense_body(m, me, sensor).head_angle, 45.0);
  me.neck = Angle::rad(-60.4 * (std::numbers::pi / 180.0));
  EXPECT_EQ(make_sense_body(m, me, sensor).head_angle, -60.0);  // toward zero, not -61 or rounding
  me.neck = Angle::rad(12.7 * (std::numbers::pi / 180.0));
  EXPECT_EQ(make_sense_body(m, me, sensor).head_angle, 12.0);
}

}  // namespace
}  // namespace unison::server
