#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "see_fixture.hpp"

namespace unison {
namespace {

const std::string kSensors = std::string(UNISON_FIXTURES_DIR) + "/rcssserver-19/golden/sensors/";

struct Stats {
  int frames = 0, solved = 0;
  std::vector<double> pos_err;
  double body_err_sum = 0, body_err_max = 0, head_err_sum = 0;
  int within_3sigma = 0;
  [[nodiscard]] double mean() const {
    double s = 0;
    for (double e : pos_err) s += e;
    return pos_err.empty() ? 0 : s / pos_err.size();
  }
  [[nodiscard]] double quantile(double q) const {
    auto v = pos_err;
    std::sort(v.begin(), v.end());
    return v.empty() ? 0 : v[std::min(v.size() - 1, static_cast<std::size_t>(q * v.size()))];
  }
  [[nodiscard]] double max() const {
    return pos_err.empty() ? 0 : *std::max_element(pos_err.begin(), pos_err.end());
  }
};

Stats run(const std::vector<testing::SeeFrame>& frames, const LocalizationParams& params, bool use_seed) {
  Stats st;
  std::optional<LocalizationResult> prev;
  Cycle prev_time = 0;
  for (const auto& fr : frames) {
    ++st.frames;
    LocalizationInput in;
    in.flags = fr.flags;
    in.lines = fr.lines;
    in.neck = Angle::deg(fr.neck_deg);
    in.focus_dist = fr.focus_dist;
    in.focus_dir = fr.focus_dir;
    if (use_seed && prev) {
      // The previous estimate, NOT moved (no motion model here: the worst case for the seed).
      const double dt = std::max(1, fr.time - prev_time);
      in.seed = PoseSeed{prev->pos, prev->head, 1.0 * dt, 60.0 * dt};
    }
    const auto r = localize(in, params);
    if (!r) continue;
    ++st.solved;
    const double e = r->pos.dist(fr.true_pos);
    st.pos_err.push_back(e);
    const double eb = std::fabs(Angle::normalize_deg(r->body.deg() - fr.true_body_deg));
    const double eh = std::fabs(Angle::normalize_deg(r->head.deg() - (fr.true_body_deg + fr.true_neck_deg)));
    st.body_err_sum += eb;
    st.head_err_sum += eh;
    st.body_err_max = std::max(st.body_err_max, eb);
    if (e <= 3.0 * std::max(r->pos_sigma, 1e-3)) ++st.within_3sigma;
    prev = *r;
    prev_time = fr.time;
  }
  return st;
}

class GoldenSensors : public ::testing::TestWithParam<std::pair<const char*, DistNoise>> {};

TEST_P(GoldenSensors, MeetsAccuracyGoals) {
  const auto [file, noise] = GetParam();
  const auto frames = testing::read_frames(kSensors + file);
  ASSERT_GT(frames.size(), 200u) << file;
  std::size_t flags = 0, lines = 0;
  for (const auto& f : frames) flags += f.flags.size(), lines += f.lines.size();
  LocalizationParams params;
  params.noise = noise;
  for (bool seeded : {false, true}) {
    const Stats st = run(frames, params, seeded);
    std::printf(
        "%-28s %-9s sees %d solved %d (flags %zu lines %zu): pos err mean %.3f p95 %.3f max %.3f m, "
        "body err mean %.3f max %.3f deg, head err mean %.3f deg, within 3 sigma %.1f%%\n",
        file, seeded ? "seeded" : "unseeded", st.frames, st.solved, flags, lines, st.mean(),
        st.quantile(0.95), st.max(), st.body_err_sum / st.solved, st.body_err_max,
        st.head_err_sum / st.solved, 100.0 * st.within_3sigma / st.solved);
    EXPECT_EQ(st.solved, st.frames);
    EXPECT_LE(st.mean(), 0.25);
    EXPECT_LE(st.quantile(0.95), 0.6);
    EXPECT_LE(st.body_err_sum / st.solved, 2.0);
    EXPECT_LE(st.body_err_max, 6.0);
  }
  // Robustness: only the 3 nearest flags of each see (plus the lines), seeded.
  auto sparse = frames;
  for (auto& f : sparse) {
    std::sort(f.flags.begin(), f.flags.end(), [](const auto& a, const auto& b) { return a.dist < b.dist; });
    if (f.flags.size() > 3) f.flags.resize(3);
  }
  const Stats st = run(sparse, params, true);
  std::printf(
      "%-28s %-9s sees %d solved %d: pos err mean %.3f p95 %.3f max %.3f m, body err mean %.3f max %.3f "
      "deg\n",
      file, "3 flags", st.frames, st.solved, st.mean(), st.quantile(0.95), st.max(),
      st.body_err_sum / st.solved, st.body_err_max);
  EXPECT_EQ(st.solved, st.frames);
  EXPECT_LE(st.mean(), 0.5);
  EXPECT_LE(st.body_err_sum / st.solved, 2.0);
}

INSTANTIATE_TEST_SUITE_P(Rcssserver19, GoldenSensors,
                         ::testing::Values(std::pair{"sensors_v18.txt.gz", DistNoise::FocusQuantize},
                                           std::pair{"sensors_v19_gaussian.txt.gz", DistNoise::Gaussian},
                                           std::pair{"sensors_v19_quantize.txt.gz",
                                                     DistNoise::FocusQuantize}));

/// Synthetic, noise-free sees: the solver must return the exact pose, also far from the seed
/// and across the +-180 deg wrap of the head angle.
TEST(Localization, ExactOnNoiseFreeSynthetic) {
  std::mt19937 rng(42);
  std::uniform_real_distribution<double> ux(-50, 50), uy(-32, 32), ua(-180, 180);
  int checked = 0;
  for (int k = 0; k < 300; ++k) {
    const Vec2 p{ux(rng), uy(rng)};
    const Angle head = Angle::deg(k % 10 == 0 ? 179.9 : ua(rng));
    std::vector<FlagObservation> obs;
    for (const Landmark& lm : flags()) {
      const Vec2 d = lm.pos - p;
      const double rel = Angle::normalize_deg((d.dir() - head).deg());
      if (std::fabs(rel) < 60.0) obs.push_back({lm.pos, d.length(), rel});
    }
    if (obs.size() < 2) continue;
    LocalizationInput in;
    in.flags = obs;
    in.neck = Angle::deg(30);
    const auto r = localize(in);
    ASSERT_TRUE(r) << r.error().to_string();
    EXPECT_NEAR(r->pos.dist(p), 0.0, 1e-6);
    EXPECT_NEAR(std::fabs((r->head - head).deg()), 0.0, 1e-6);
    EXPECT_NEAR(std::fabs((r->body - (head - Angle::deg(30))).deg()), 0.0, 1e-6);
    ++checked;
  }
  std::printf("checked %d synthetic poses\n", checked);
  EXPECT_GT(checked, 250);
}

TEST(Localization, LineGivesHeadWithOneFlag) {
  // Player at (10, 5), head 20 deg, sees the right goal line and the flag (f r 0).
  const Vec2 p{10, 5};
  const double head = 20.0;
  const auto lr = find_landmark("l r");
  const auto fr0 = find_landmark("f r 0");
  ASSERT_TRUE(lr && fr0);
  // sendLine: normal 0 (line to the right), sight = 0 - 20 = -20 -> dir = -20 + 90 = 70.
  const double sight = -20.0;
  const double dist = (52.5 - p.x) / std::cos(sight * std::numbers::pi / 180);
  const auto line = *line_observation(landmark(*lr), dist, sight + 90.0);
  const Vec2 d = landmark(*fr0).pos - p;
  const FlagObservation flag{landmark(*fr0).pos, d.length(), Angle::normalize_deg(d.dir().deg() - head)};
  LocalizationInput in;
  in.flags = std::span(&flag, 1);
  in.lines = std::span(&line, 1);
  const auto r = localize(in);
  ASSERT_TRUE(r) << r.error().to_string();
  EXPECT_NEAR(r->pos.dist(p), 0.0, 1e-6);
  EXPECT_NEAR(r->head.deg(), head, 1e-6);
  EXPECT_EQ(r->lines_used, 1);
}

TEST(Localization, RightSideFrameIsTheRotatedGlobalFrame) {
  // A right-side player at global (20, -10), global head 135 deg, works in its own frame where
  // it stands at (-20, 10) with head -45 deg; relative directions are the same in both.
  const Vec2 g{20, -10};
  const Angle gh = Angle::deg(135);
  std::vector<FlagObservation> obs;
  for (const Landmark& lm : flags()) {
    const Vec2 d = lm.pos - g;
    const double rel = Angle::normalize_deg((d.dir() - gh).deg());
    if (std::fabs(rel) < 45.0) obs.push_back(*flag_observation(lm, d.length(), rel, Side::Right));
  }
  ASSERT_GE(obs.size(), 3u);
  LocalizationInput in;
  in.flags = obs;
  const auto r = localize(in);
  ASSERT_TRUE(r);
  EXPECT_NEAR(r->pos.dist({-20, 10}), 0.0, 1e-6);
  EXPECT_NEAR(r->head.deg(), -45.0, 1e-6);
}

TEST(Localization, RefusesUnderdeterminedInput) {
  LocalizationInput in;
  EXPECT_FALSE(localize(in));
  const FlagObservation one{{0, 0}, 10, 0};
  in.flags = std::span(&one, 1);
  EXPECT_FALSE(localize(in));
  in.seed = PoseSeed{{-10, 0}, Angle::deg(0), 1.0, 5.0};
  const auto r = localize(in);
  ASSERT_TRUE(r);
  EXPECT_NEAR(r->pos.dist({-10, 0}), 0.0, 1e-3);
}

}  // namespace
}  // namespace unison
