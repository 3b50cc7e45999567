// The landmark table against the real rcssserver 19.0.0: fullstate observers (true pose) and the
// dist/dir of every landmark they were sent in (see ...), golden/sensors (quantisation noise).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <numbers>
#include <set>
#include <string>
#include <vector>

#include "unison/model/pitch.hpp"
#include "unison/protocol/server_messages.hpp"
#include "unison/test_support/fixture_trace.hpp"

namespace unison {
namespace {

double norm_deg(double a) {
  while (a > 180.0) a -= 360.0;
  while (a <= -180.0) a += 360.0;
  return a;
}

TEST(Pitch, TableHas55FlagsAnd4LinesWithUniqueNames) {
  EXPECT_EQ(flags().size(), 55u);
  EXPECT_EQ(lines().size(), 4u);
  int goals = 0;
  for (const Landmark& f : flags()) {
    EXPECT_NE(f.kind, LandmarkKind::Line) << f.name;
    goals += f.kind == LandmarkKind::Goal;
  }
  EXPECT_EQ(goals, 2);
  for (const Landmark& l : lines()) EXPECT_EQ(l.kind, LandmarkKind::Line) << l.name;
  for (int i = 0; i < kNumLandmarks; ++i) {
    const auto id = find_landmark(landmarks()[i].name);
    ASSERT_TRUE(id) << landmarks()[i].name;
    EXPECT_EQ(*id, i);
  }
}

TEST(Pitch, LookupByName) {
  const auto at = [](std::string_view n) { return landmark(*find_landmark(n)).pos; };
  EXPECT_EQ(at("f c"), (Vec2{0, 0}));
  EXPECT_EQ(at("f l t"), (Vec2{-52.5, -34}));
  EXPECT_EQ(at("f p r b"), (Vec2{36, 20.16}));
  EXPECT_EQ(at("f g l t"), (Vec2{-52.5, -7.01}));
  EXPECT_EQ(at("f t l 50"), (Vec2{-50, -39}));
  EXPECT_EQ(at("f r b 30"), (Vec2{57.5, 30}));
  EXPECT_EQ(at("(g l)"), (Vec2{-52.5, 0}));
  EXPECT_EQ(landmark(*find_landmark("l b")).kind, LandmarkKind::Line);
  EXPECT_FALSE(find_landmark("F"));
  EXPECT_FALSE(find_landmark("f"));
  EXPECT_FALSE(find_landmark("f c x"));
  EXPECT_FALSE(find_landmark(""));
  EXPECT_FALSE(find_landmark("()"));
}

TEST(Pitch, Geometry) {
  const ServerParams sp;
  EXPECT_DOUBLE_EQ(Pitch::kHalfLength, 52.5);
  EXPECT_DOUBLE_EQ(Pitch::kHalfWidth, 34.0);
  const Rect pl = Pitch::penalty_area(Side::Left);
  EXPECT_DOUBLE_EQ(pl.max.x, -36.0);
  EXPECT_DOUBLE_EQ(pl.max.y, 20.16);
  EXPECT_TRUE(Pitch::penalty_area(Side::Right).contains({40, 0}));
  EXPECT_FALSE(Pitch::goal_area(Side::Right).contains({40, 0}));
  EXPECT_DOUBLE_EQ(Pitch::goal_area(Side::Left).max.y, 9.16);
  EXPECT_DOUBLE_EQ(Pitch::penalty_spot(Side::Right).x, 41.5);
  EXPECT_DOUBLE_EQ(Pitch::center_circle().radius, 9.15);
  const auto posts = Pitch::goal_posts(sp);
  EXPECT_DOUBLE_EQ(posts[0].center.x, -52.44);
  EXPECT_DOUBLE_EQ(posts[0].center.y, -7.07);
  EXPECT_DOUBLE_EQ(posts[3].center.x, 52.44);
  EXPECT_DOUBLE_EQ(posts[3].center.y, 7.07);
  EXPECT_DOUBLE_EQ(Pitch::goal_mouth(Side::Right, sp).b.y, 7.01);
  const Segment lt = line_segment(landmark(*find_landmark("l t")));
  EXPECT_DOUBLE_EQ(lt.a.y, -34.0);
  EXPECT_DOUBLE_EQ(lt.b.x, 52.5);
}

// ---- the recordings, read by tests/support and typed by core/protocol ------------------------

struct TruePose {
  int time = -1;
  double x = 0, y = 0, body = 0, neck = 0, focus_dist = 0;
};

struct Stats {
  std::map<std::string, int> flag_sightings;  // name -> count
  int line_sightings = 0;
  int failures = 0;
  double worst_dist_ratio = 0, worst_dir_ratio = 0;  // error / tolerance
  std::string worst;
};

// One observer message (fullstate or see) of `client` ("l1".."l6"); `post_y` is the goal-post
// flag |y| to check against (the table's by default; a negative control uses 7.32).
void process(const std::string& client, const protocol::ServerMessage& msg,
             std::map<std::string, TruePose>& poses, Stats& st, double post_y) {
  if (const auto* fs = std::get_if<protocol::Fullstate>(&msg)) {
    const auto id = test_support::client_player(client);
    for (const protocol::FullstatePlayer& p : fs->players) {
      if (!id || p.side != id->side || p.unum != id->unum) continue;
      poses[client] = TruePose{fs->time, p.x, p.y, p.body, p.neck, std::abs(p.focus_dist.value_or(0.0))};
    }
    return;
  }
  const auto* see = std::get_if<protocol::See>(&msg);
  if (!see) return;
  const int t = see->time;
  const auto it = poses.find(client);
  if (it == poses.end() || it->second.time != t) return;
  const TruePose& me = it->second;
  const double head = me.body + me.neck;
  // Quantisation (visualsenderplayer.cpp): dist' = q(exp(q(ln d, 0.01)), 0.1), averaged with the
  // same error of the focus distance; each log-quantisation error is at most (e^0.005 - 1) d.
  constexpr double kRel = 0.00502;
  constexpr double kDirTol = 0.5 + 0.01;  // rint() of the degrees + fullstate's 6 digits
  for (const protocol::SeenObject& o : see->objects) {
    const protocol::ObjectName& n = o.name;
    if (n.out_of_view || !o.dist) continue;
    const char kind = n.kind == protocol::ObjectKind::Flag   ? 'f'
                      : n.kind == protocol::ObjectKind::Goal ? 'g'
                      : n.kind == protocol::ObjectKind::Line ? 'l'
                                                             : 0;
    if (!kind) continue;
    const std::string name = std::string(1, kind) + " " + n.id;
    const auto id = find_landmark(name);
    if (!id) continue;
    const double seen_dist = *o.dist, seen_dir = o.dir;
    const Landmark& lm = landmark(*id);
    if (lm.kind == LandmarkKind::Line) {
      // rcssserver sendLine(): distance along the line of sight to the line, direction of the
      // line relative to the normal, both from the true head direction.
      const bool vert = lm.pos.y == 0.0;
      const double p2l = vert ? lm.pos.x - me.x : lm.pos.y - me.y;
      const double normal = vert ? (p2l > 0 ? 0.0 : 180.0) : (p2l > 0 ? 90.0 : -90.0);
      const double a = norm_deg(normal - head);
      const double dist = std::abs(p2l / std::cos(a * std::numbers::pi / 180.0));
      const double dir = a > 0 ? a - 90.0 : a + 90.0;
      const double tol_d =
          kRel * dist + 0.05 + 0.01 + dist * std::abs(std::tan(a * std::numbers::pi / 180.0)) * 2e-5;
      const double rd = std::abs(seen_dist - dist) / tol_d, ra = std::abs(norm_deg(seen_dir - dir)) / kDirTol;
      ++st.line_sightings;
      if (rd > 1.0 || ra > 1.0) ++st.failures;
      continue;
    }
    Vec2 pos = lm.pos;
    if (std::abs(pos.y) == 7.01) pos.y = std::copysign(post_y, pos.y);
    const double dx = pos.x - me.x, dy = pos.y - me.y;
    const double dist = std::hypot(dx, dy);
    const double dir = norm_deg(std::atan2(dy, dx) * 180.0 / std::numbers::pi - head);
    const double fd_max = dist + me.focus_dist;  // triangle inequality for the focus distance
    const double tol_d = kRel * (dist + fd_max) / 2.0 + 0.05 + 0.001;
    const double rd = std::abs(seen_dist - dist) / tol_d, ra = std::abs(norm_deg(seen_dir - dir)) / kDirTol;
    ++st.flag_sightings[std::string(lm.name)];
    if (rd > 1.0 || ra > 1.0) ++st.failures;
    if (std::max(rd, ra) > std::max(st.worst_dist_ratio, st.worst_dir_ratio)) {
      st.worst = name + " t=" + std::to_string(t) + " seen " + std::to_string(seen_dist) + "/" +
                 std::to_string(seen_dir) + " expected " + std::to_string(dist) + "/" + std::to_string(dir);
    }
    st.worst_dist_ratio = std::max(st.worst_dist_ratio, rd);
    st.worst_dir_ratio = std::max(st.worst_dir_ratio, ra);
  }
}

Stats check_recordings(double post_y) {
  Stats st;
  const std::string dir = std::string(UNISON_FIXTURES_DIR) + "/rcssserver-19/golden/sensors/";
  // The quantisation-noise runs only: with (gaussian_see) the distances carry Gaussian noise.
  for (const char* run : {"sensors_v18", "sensors_v19_quantize"}) {
    for (const std::string suffix : {".txt.gz", "_others.txt.gz"}) {
      std::map<std::string, TruePose> poses;
      const auto lines = test_support::read_fixture_trace(dir + run + suffix);
      EXPECT_TRUE(lines) << (lines ? "" : lines.error().to_string());
      if (!lines) continue;
      for (const test_support::TraceLine& l : *lines) {
        // The observers l1..l6; fullstates and sees only (the others are not needed here).
        if (l.kind != test_support::TraceLine::Kind::FromServer || !l.client.starts_with("l")) continue;
        if (!l.text.starts_with("(see ") && !l.text.starts_with("(fullstate ")) continue;
        auto msg = protocol::parse_server_message(l.text);
        EXPECT_TRUE(msg) << l.line << ": " << (msg ? "" : msg.error().to_string());
        if (msg) process(l.client, *msg, poses, st, post_y);
      }
    }
  }
  return st;
}

TEST(Pitch, FlagPositionsMatchRealServerSightings) {
  const Stats st = check_recordings(7.01);
  int sightings = 0;
  for (const auto& [name, n] : st.flag_sightings) sightings += n;
  std::printf(
      "[pitch] checked %zu of %d flags in %d sightings, %d line sightings; failures %d; "
      "worst error/tolerance: dist %.3f dir %.3f (%s)\n",
      st.flag_sightings.size(), kNumFlags, sightings, st.line_sightings, st.failures, st.worst_dist_ratio,
      st.worst_dir_ratio, st.worst.c_str());
  std::string unseen;
  for (const Landmark& f : flags()) {
    if (!st.flag_sightings.count(std::string(f.name))) unseen += " (" + std::string(f.name) + ")";
  }
  std::printf("[pitch] flags never seen:%s\n", unseen.empty() ? " none" : unseen.c_str());
  EXPECT_EQ(st.failures, 0);
  EXPECT_GE(st.flag_sightings.size(), 50u);
  EXPECT_GT(sightings, 5000);
  EXPECT_GT(st.line_sightings, 100);
}

TEST(Pitch, OldGoalPostFlagPositionIsRejectedByTheRecordings) {
  // Negative control: the 14.64 m goal's post flags (y = +-7.32) do not fit the real server.
  const Stats st = check_recordings(7.32);
  std::printf("[pitch] with post flags at +-7.32: %d failing sightings\n", st.failures);
  EXPECT_GT(st.failures, 0);
}

}  // namespace
}  // namespace unison
