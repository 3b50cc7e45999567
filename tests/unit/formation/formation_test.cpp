#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>

#include "unison/formation/formation.hpp"

namespace unison {
namespace {

const std::filesystem::path kDir = std::filesystem::path(UNISON_SOURCE_DIR) / "formations";

constexpr const char* kRoles =
    "role 1 Goalie G 1\n"
    "role 2 CenterBackL DF 3\n"
    "role 3 CenterBackR DF 2\n"
    "role 4 SideBackL DF 5\n"
    "role 5 SideBackR DF 4\n"
    "role 6 DefensiveHalf MF 6\n"
    "role 7 OffensiveHalfL MF 8\n"
    "role 8 OffensiveHalfR MF 7\n"
    "role 9 SideForwardL FW 10\n"
    "role 10 SideForwardR FW 9\n"
    "role 11 CenterForward FW 11\n";

/// A symmetric sample row: homes depend linearly on the ball.
std::string row(double bx, double by) {
  const double base_x[11] = {-50, -40, -40, -38, -38, -30, -20, -20, -8, -8, -5};
  const double base_y[11] = {0, -7, 7, -20, 20, 0, -12, 12, -22, 22, 0};
  std::string s = "sample " + std::to_string(bx) + " " + std::to_string(by) + " ->";
  for (int i = 0; i < 11; ++i) {
    const double x = base_x[i] + (i == 0 ? 0.0 : 0.2 * bx);
    const double y = base_y[i] + (i == 0 ? 0.1 : 0.3) * by;
    s += " " + std::to_string(x) + " " + std::to_string(y);
  }
  return s + "\n";
}

std::string small_file() {
  std::string t = "# test\nunison-formation 1\nname small\nsymmetry mirror-y\n";
  t += kRoles;
  t += row(-52.5, 0) + row(0, 0) + row(52.5, 0) + row(-30, 30) + row(10, 34) + row(45, 20);
  return t;
}

TEST(Formation, ParsesAndMirrors) {
  auto f = parse_formation(small_file(), "small.conf");
  ASSERT_TRUE(f) << f.error().to_string();
  EXPECT_EQ(f->name(), "small");
  EXPECT_TRUE(f->symmetric());
  EXPECT_EQ(f->samples().size(), 9u);  // 6 explicit + 3 mirrored (y != 0)
  EXPECT_EQ(f->roles()[1].name, "CenterBackL");
  EXPECT_EQ(f->roles()[1].mirror, 3);
  EXPECT_EQ(f->roles()[0].type, RoleType::Goalie);
}

TEST(Formation, ExactAtSamplesAndSymmetric) {
  auto f = parse_formation(small_file(), "small.conf");
  ASSERT_TRUE(f);
  int checked = 0;
  for (const FormationSample& s : f->samples()) {
    const auto h = f->home_positions(s.ball);
    for (int r = 0; r < kMaxPlayers; ++r) {
      EXPECT_NEAR(h[r].dist(s.homes[r]), 0.0, 1e-9) << "line " << s.line << " role " << r + 1;
      EXPECT_NEAR(f->home_position(r + 1, s.ball).dist(s.homes[r]), 0.0, 1e-9);
      ++checked;
    }
  }
  // Mirror property at arbitrary balls: homes(x,-y)[k] == mirror(homes(x,y)[M(k)]).
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> ux(-60, 60), uy(-40, 40);
  for (int k = 0; k < 500; ++k) {
    const Vec2 b{ux(rng), uy(rng)};
    const auto h = f->home_positions(b);
    const auto m = f->home_positions({b.x, -b.y});
    for (const Role& r : f->roles()) {
      EXPECT_NEAR(m[r.unum - 1].x, h[r.mirror - 1].x, 1e-9);
      EXPECT_NEAR(m[r.unum - 1].y, -h[r.mirror - 1].y, 1e-9);
    }
  }
  std::printf("checked %d sample positions and 500 mirrored balls\n", checked);
}

TEST(Formation, LinearDataIsReproducedEverywhereInsideAndContinuous) {
  // The rows are linear in the ball, so barycentric interpolation reproduces them exactly
  // inside the hull; outside it the projected ball is used.
  auto f = parse_formation(small_file(), "small.conf");
  ASSERT_TRUE(f);
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> ux(-70, 70), uy(-45, 45), step(-1e-4, 1e-4);
  int inside = 0, outside = 0;
  for (int k = 0; k < 3000; ++k) {
    const Vec2 b{ux(rng), uy(rng)};
    const Barycentric loc = f->triangulation().locate(b);
    Vec2 used{};
    for (int i = 0; i < 3; ++i) used += f->triangulation().points()[loc.v[i]] * loc.w[i];
    (loc.inside ? inside : outside)++;
    if (!loc.inside) {
      EXPECT_GT(used.dist(b), 0.0);
    }
    const auto h = f->home_positions(b);
    EXPECT_NEAR(h[3].x, -38.0 + 0.2 * used.x, 1e-9);
    EXPECT_NEAR(h[3].y, -20.0 + 0.3 * used.y, 1e-9);
    // Continuity: a tiny move of the ball moves every home by at most a small multiple of it.
    const Vec2 b2{b.x + step(rng), b.y + step(rng)};
    const auto h2 = f->home_positions(b2);
    for (int r = 0; r < kMaxPlayers; ++r) EXPECT_LT(h[r].dist(h2[r]), 1e-3);
  }
  std::printf("interpolated %d balls inside and %d outside the hull\n", inside, outside);
  EXPECT_GT(inside, 100);
  EXPECT_GT(outside, 100);
}

TEST(Formation, HullExteriorUsesNearestEdge) {
  auto f = parse_formation(small_file(), "small.conf");
  ASSERT_TRUE(f);
  // Far beyond the right goal line on the axis: the nearest hull point is the (52.5, 0) sample.
  const auto h = f->home_positions({80, 0});
  const auto s = f->home_positions({52.5, 0});
  for (int r = 0; r < kMaxPlayers; ++r) EXPECT_NEAR(h[r].dist(s[r]), 0.0, 1e-9);
}

TEST(Formation, ShippedFilesLoadAndStayOnThePitch) {
  auto set = load_formation_set(kDir);
  ASSERT_TRUE(set) << set.error().to_string();
  int checked = 0;
  for (Situation sit : kAllSituations) {
    const Formation& f = set->get(sit);
    EXPECT_GE(f.samples().size(), 20u) << formation_file_name(sit);
    for (double bx = -55; bx <= 55; bx += 2.5) {
      for (double by = -36; by <= 36; by += 2) {
        const auto h = f.home_positions({bx, by});
        for (int r = 0; r < kMaxPlayers; ++r) {
          EXPECT_LE(std::fabs(h[r].x), 52.5) << formation_file_name(sit);
          EXPECT_LE(std::fabs(h[r].y), 34.0) << formation_file_name(sit);
          if (sit == Situation::BeforeKickOff) {
            EXPECT_LT(h[r].x, 0.0) << "before kick-off: role " << r + 1 << " in the opponent half";
            EXPECT_GE(h[r].length(), 9.15) << "before kick-off: role " << r + 1 << " in the centre circle";
          }
          ++checked;
        }
        // Goalie stays near its goal, field players are distinct.
        EXPECT_LT(h[0].x, -40.0);
        for (int a = 0; a < kMaxPlayers; ++a)
          for (int b = a + 1; b < kMaxPlayers; ++b)
            EXPECT_GT(h[a].dist(h[b]), 1.0) << formation_file_name(sit);
      }
    }
  }
  std::printf("checked %d home positions of 6 shipped formations\n", checked);
}

TEST(Formation, ShippedDefenseIsDeeperThanOffense) {
  auto def = load_formation(kDir / "defense.conf");
  auto off = load_formation(kDir / "offense.conf");
  ASSERT_TRUE(def && off);
  for (double bx = -40; bx <= 40; bx += 10) {
    double xd = 0, xo = 0;
    for (const Vec2& p : def->home_positions({bx, 0})) xd += p.x;
    for (const Vec2& p : off->home_positions({bx, 0})) xo += p.x;
    EXPECT_LT(xd, xo) << bx;
  }
}

/// Replaces the first occurrence of `from` by `to`.
std::string patched(std::string text, const std::string& from, const std::string& to) {
  const auto p = text.find(from);
  EXPECT_NE(p, std::string::npos) << from;
  return text.replace(p, from.size(), to);
}

void expect_error(const std::string& text, const std::string& where, const std::string& what) {
  auto f = parse_formation(text, "bad.conf");
  ASSERT_FALSE(f) << "expected an error at " << where;
  EXPECT_EQ(f.error().where, where) << f.error().to_string();
  EXPECT_NE(f.error().message.find(what), std::string::npos) << f.error().to_string();
}

TEST(Formation, BadFilesNameFileAndLine) {
  const std::string good = small_file();
  // Line numbers: 1 comment, 2 header, 3 name, 4 symmetry, 5..15 roles, 16..21 samples.
  expect_error(patched(good, "unison-formation 1", "unison-formation 2"), "bad.conf:2",
               "unsupported format version 2");
  expect_error(patched(good, "unison-formation 1", "formation 1"), "bad.conf:2",
               "expected 'unison-formation 1'");
  expect_error(patched(good, "role 7 OffensiveHalfL MF 8", "role 12 OffensiveHalfL MF 8"), "bad.conf:11",
               "unknown role number '12'");
  expect_error(patched(good, "role 7 OffensiveHalfL MF 8", "role 7 OffensiveHalfL XX 8"), "bad.conf:11",
               "unknown role type 'XX'");
  expect_error(patched(good, "role 7 OffensiveHalfL MF 8", "role 6 OffensiveHalfL MF 8"), "bad.conf:11",
               "role 6 already defined on line 10");
  expect_error(patched(good, "role 7 OffensiveHalfL MF 8", "role 7 OffensiveHalfL MF 9"), "bad.conf:11",
               "role 7 mirrors role 9");
  expect_error(patched(good, "role 7 OffensiveHalfL MF 8\n", ""), "bad.conf:15",
               "sample before role 7 is defined");
  expect_error(
      patched(good, "sample 0.000000 0.000000 -> -50.000000", "sample 0.000000 0.000000 -> -5O.000000"),
      "bad.conf:17", "bad number '-5O.000000'");
  expect_error(patched(good, "sample 0.000000 0.000000 -> -50.000000 0.000000",
                       "sample 0.000000 0.000000 -> -50.000000"),
               "bad.conf:17", "expected 25 fields, got 24");
  expect_error(good + row(0, 0), "bad.conf:22", "duplicate sample: ball (0, 0) already given on line 17");
  expect_error(good + row(-30, -30), "bad.conf:22", "is the mirror of the sample on line 19");
  expect_error(
      patched(good, "sample 0.000000 0.000000 -> -50.000000", "sample 0.000000 0.000000 -> -60.000000"),
      "bad.conf:17", "home of role 1 (-60, 0) is off the pitch");
  expect_error(
      patched(good, "-50.000000 0.000000 -40.000000 -7.000000", "-50.000000 0.000000 -40.000000 -7.500000"),
      "bad.conf:17", "not mirror-symmetric");
  expect_error(good + "kick 1 2\n", "bad.conf:22", "unknown statement 'kick'");
  {
    std::string few = "unison-formation 1\nsymmetry none\n";
    for (int i = 1; i <= 11; ++i) few += "role " + std::to_string(i) + " R" + std::to_string(i) + " MF -\n";
    few += row(0, 0) + row(10, 10);
    expect_error(few, "bad.conf:15", "fewer than 3 samples (2 after mirroring)");
    expect_error(few + row(20, 20), "bad.conf:16", "collinear");
  }
  auto missing = load_formation(kDir / "no-such-file.conf");
  ASSERT_FALSE(missing);
  EXPECT_NE(missing.error().to_string().find("no-such-file.conf: cannot open file"), std::string::npos);
}

}  // namespace
}  // namespace unison
