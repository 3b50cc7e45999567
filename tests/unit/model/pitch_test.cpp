// The landmark table against the real rcssserver 19.0.0: fullstate observers (true pose) and the
// dist/dir of every landmark they were sent in (see ...), golden/sensors (quantisation noise).
#include <gtest/gtest.h>
#include <zlib.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "unison/model/pitch.hpp"

namespace unison {
namespace {

constexpr double kPi = 3.14159265358979323846;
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

// ---- a test-local reader for the recordings: numbers only ------------------------------------

std::vector<std::string> read_gz_lines(const std::string& path) {
  std::vector<std::string> out;
  gzFile f = gzopen(path.c_str(), "rb");
  if (!f) return out;
  std::string cur;
  char buf[1 << 16];
  int n;
  while ((n = gzread(f, buf, sizeof buf)) > 0) {
    for (int i = 0; i < n; ++i) {
      if (buf[i] == '\n') {
        out.push_back(std::move(cur));
        cur.clear();
      } else {
        cur.push_back(buf[i]);
      }
    }
  }
  if (!cur.empty()) out.push_back(std::move(cur));
  gzclose(f);
  return out;
}

// Reads whitespace-separated numbers from s at pos until a ')' or '(' (pos is left on it).
std::vector<double> numbers(const std::string& s, size_t& pos) {
  std::vector<double> v;
  while (pos < s.size() && s[pos] != ')' && s[pos] != '(') {
    if (s[pos] == ' ') {
      ++pos;
      continue;
    }
    char* end = nullptr;
    const double x = std::strtod(s.c_str() + pos, &end);
    if (end == s.c_str() + pos) break;
    v.push_back(x);
    pos = static_cast<size_t>(end - s.c_str());
  }
  return v;
}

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

// One observer message line "S> lN (fullstate ...)" or "S> lN (see ...)"; `post_y` is the
// goal-post flag |y| to check against (the table's by default; a negative control uses 7.32).
void process(const std::string& line, std::map<std::string, TruePose>& poses, Stats& st, double post_y) {
  if (line.rfind("S> l", 0) != 0) return;
  const size_t sp = line.find(' ', 3);
  const std::string client = line.substr(3, sp - 3);
  const std::string body = line.substr(sp + 1);
  if (body.rfind("(fullstate ", 0) == 0) {
    const int t = std::atoi(body.c_str() + 11);
    const std::string key = "((p l " + client.substr(1) + " 0) ";
    size_t p = body.find(key);
    if (p == std::string::npos) return;
    p += key.size();
    const auto v = numbers(body, p);
    if (v.size() < 6) return;
    TruePose tp{t, v[0], v[1], v[4], v[5], 0.0};
    const size_t fp = body.find("(focus_point ", p);
    if (fp != std::string::npos) {
      size_t q = fp + 13;
      const auto f = numbers(body, q);
      if (!f.empty()) tp.focus_dist = std::abs(f[0]);
    }
    poses[client] = tp;
    return;
  }
  if (body.rfind("(see ", 0) != 0) return;
  const int t = std::atoi(body.c_str() + 5);
  const auto it = poses.find(client);
  if (it == poses.end() || it->second.time != t) return;
  const TruePose& me = it->second;
  const double head = me.body + me.neck;
  // Quantisation (visualsenderplayer.cpp): dist' = q(exp(q(ln d, 0.01)), 0.1), averaged with the
  // same error of the focus distance; each log-quantisation error is at most (e^0.005 - 1) d.
  constexpr double kRel = 0.00502;
  constexpr double kDirTol = 0.5 + 0.01;  // rint() of the degrees + fullstate's 6 digits
  size_t p = 0;
  while ((p = body.find("((", p)) != std::string::npos) {
    const size_t e = body.find(')', p);
    const std::string name = body.substr(p + 2, e - p - 2);
    size_t q = e + 1;
    const auto v = numbers(body, q);
    p = q;
    const auto id = find_landmark(name);
    if (!id || v.size() < 2) continue;
    const Landmark& lm = landmark(*id);
    if (lm.kind == LandmarkKind::Line) {
      // rcssserver sendLine(): distance along the line of sight to the line, direction of the
      // line relative to the normal, both from the true head direction.
      const bool vert = lm.pos.y == 0.0;
      const double p2l = vert ? lm.pos.x - me.x : lm.pos.y - me.y;
      const double normal = vert ? (p2l > 0 ? 0.0 : 180.0) : (p2l > 0 ? 90.0 : -90.0);
      const double a = norm_deg(normal - head);
      const double dist = std::abs(p2l / std::cos(a * kPi / 180.0));
      const double dir = a > 0 ? a - 90.0 : a + 90.0;
      const double tol_d = kRel * dist + 0.05 + 0.01 + dist * std::abs(std::tan(a * kPi / 180.0)) * 2e-5;
      const double rd = std::abs(v[0] - dist) / tol_d, ra = std::abs(norm_deg(v[1] - dir)) / kDirTol;
      ++st.line_sightings;
      if (rd > 1.0 || ra > 1.0) ++st.failures;
      continue;
    }
    Vec2 pos = lm.pos;
    if (std::abs(pos.y) == 7.01) pos.y = std::copysign(post_y, pos.y);
    const double dx = pos.x - me.x, dy = pos.y - me.y;
    const double dist = std::hypot(dx, dy);
    const double dir = norm_deg(std::atan2(dy, dx) * 180.0 / kPi - head);
    const double fd_max = dist + me.focus_dist;  // triangle inequality for the focus distance
    const double tol_d = kRel * (dist + fd_max) / 2.0 + 0.05 + 0.001;
    const double rd = std::abs(v[0] - dist) / tol_d, ra = std::abs(norm_deg(v[1] - dir)) / kDirTol;
    ++st.flag_sightings[std::string(lm.name)];
    if (rd > 1.0 || ra > 1.0) ++st.failures;
    if (std::max(rd, ra) > std::max(st.worst_dist_ratio, st.worst_dir_ratio)) {
      st.worst = name + " t=" + std::to_string(t) + " seen " + std::to_string(v[0]) + "/" + std::to_string(v[1]) +
                 " expected " + std::to_string(dist) + "/" + std::to_string(dir);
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
      const auto ls = read_gz_lines(dir + run + suffix);
      EXPECT_FALSE(ls.empty()) << dir + run + suffix;
      for (const std::string& l : ls) process(l, poses, st, post_y);
    }
  }
  return st;
}

TEST(Pitch, FlagPositionsMatchRealServerSightings) {
  const Stats st = check_recordings(7.01);
  int sightings = 0;
  for (const auto& [name, n] : st.flag_sightings) sightings += n;
  std::printf("[pitch] checked %zu of %d flags in %d sightings, %d line sightings; failures %d; "
              "worst error/tolerance: dist %.3f dir %.3f (%s)\n",
              st.flag_sightings.size(), kNumFlags, sightings, st.line_sightings, st.failures,
              st.worst_dist_ratio, st.worst_dir_ratio, st.worst.c_str());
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
