#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "unison/learning/projector_data.hpp"
#include "unison/predictor/features.hpp"

namespace unison::predictor {
namespace {

TEST(ProjectorFeatures, HandComputedGeometry) {
  const ServerParams sp;
  const PlayerType type = PlayerType::default_type(sp);
  ASSERT_DOUBLE_EQ(type.real_speed_max(sp.max_dash_power), 1.0);  // type 0: features are raw values
  // Start at (1, 2) facing +y (90 deg, y down), moving 0.3 m/cycle along +x; target 10 m further
  // along +y, to face -x, arriving at 0.2 m/cycle.
  const MotionState s{{1.0, 2.0}, {0.3, 0.0}, Angle::deg(90)};
  const TargetState t{{1.0, 12.0}, Angle::deg(180), 0.2};
  const ProjectorFeatures f = projector_features(s, t, type, sp);
  EXPECT_NEAR(f[0], 10.0, 1e-12);
  EXPECT_NEAR(f[1], 1.0, 1e-12);  // straight ahead
  EXPECT_NEAR(f[2], 0.0, 1e-12);
  EXPECT_NEAR(f[3], 0.0, 1e-12);  // target orientation relative to the body: +90 deg
  EXPECT_NEAR(f[4], 1.0, 1e-12);
  EXPECT_NEAR(f[5], 0.0, 1e-12);  // velocity +x is -90 deg from a body at +90 deg
  EXPECT_NEAR(f[6], -0.3, 1e-12);
  EXPECT_NEAR(f[7], 0.2, 1e-12);
  EXPECT_NEAR(f[8], 0.0, 1e-12);  // target orientation relative to the line (which is +90 deg)
  EXPECT_NEAR(f[9], 1.0, 1e-12);
  EXPECT_NEAR(f[10], std::hypot(0.3, 10.0), 1e-12);
}

TEST(ProjectorFeatures, InvariantToMovingAndRotatingTheScene) {
  const ServerParams sp;
  const PlayerType type = PlayerType::default_type(sp);
  SeededRng rng(7);
  int checked = 0;
  for (int i = 0; i < 500; ++i) {
    const MotionState s{{rng.uniform(-50, 50), rng.uniform(-30, 30)},
                        {rng.uniform(-1, 1), rng.uniform(-1, 1)},
                        Angle::deg(rng.uniform(-180, 180))};
    const TargetState t{{rng.uniform(-50, 50), rng.uniform(-30, 30)},
                        Angle::deg(rng.uniform(-180, 180)),
                        rng.uniform(0, 0.4)};
    const Angle r = Angle::deg(rng.uniform(-180, 180));
    const Vec2 shift{rng.uniform(-20, 20), rng.uniform(-20, 20)};
    const MotionState s2{s.pos.rotated(r) + shift, s.vel.rotated(r), s.body + r};
    const TargetState t2{t.pos.rotated(r) + shift, t.body + r, t.speed};
    const auto a = projector_features(s, t, type, sp);
    const auto b = projector_features(s2, t2, type, sp);
    for (int k = 0; k < kProjectorNumFeatures; ++k) EXPECT_NEAR(a[k], b[k], 1e-9) << "feature " << k;
    ++checked;
  }
  std::printf("[features] %d random scenes: features invariant under rotation + translation\n", checked);
}

TEST(ProjectorFeatures, FasterTypeSeesShorterDistances) {
  const ServerParams sp;
  PlayerType fast = PlayerType::default_type(sp);
  fast.player_decay = 0.5;  // top speed 100 * 0.006 / 0.5 = 1.2, capped at 1.05
  const MotionState s{{0, 0}, {0, 0}, Angle{}};
  const TargetState t{{21, 0}, Angle{}, 0.0};
  EXPECT_NEAR(projector_features(s, t, fast, sp)[0], 20.0, 1e-9);
}

// STYLE rule 2: the generator's stored features are exactly projector_features() of the states
// it recorded (the same function at training and inference).
TEST(ProjectorFeatures, GeneratorStoresProjectorFeaturesOfRecordedStates) {
  const ServerParams sp;
  const PlayerType type = PlayerType::default_type(sp);
  ProjectorEpisodeGenerator gen(sp, type);
  std::vector<ProjectorEpisode> record;
  gen.record_to(&record);
  DatasetBuilder b(gen.num_inputs(), gen.num_outputs());
  SeededRng rng(11);
  for (int e = 0; e < 40; ++e) gen.generate_episode(e, rng, b);
  const Dataset d = b.build();
  ASSERT_EQ(record.size(), 40u);
  // Rows come episode by episode; the label T - k tells which recorded state k a row is.
  Eigen::Index row = 0;
  int patterns = 0, starts = 0;
  for (std::size_t e = 0; e < record.size(); ++e) {
    const ProjectorEpisode& ep = record[e];
    if (!ep.reached) continue;
    bool first = true;
    while (row < d.size() && d.episode[static_cast<std::size_t>(row)] == static_cast<std::int64_t>(e)) {
      const int k = ep.cycles() - static_cast<int>(d.y(row, 0));
      ASSERT_GE(k, 0);
      ASSERT_LT(k, ep.cycles());
      if (first) {
        ASSERT_EQ(k, 0) << "the start state is always a pattern";
        ++starts;
        first = false;
      }
      const auto f =
          projector_features(MotionState::of(ep.states[static_cast<std::size_t>(k)]), ep.target, type, sp);
      for (int j = 0; j < kProjectorNumFeatures; ++j) ASSERT_EQ(d.x(row, j), f[static_cast<std::size_t>(j)]);
      ++patterns;
      ++row;
    }
  }
  EXPECT_EQ(row, d.size());
  EXPECT_GE(starts, 38);
  std::printf(
      "[features] %d patterns of 40 episodes: stored features == projector_features(recorded state)\n",
      patterns);
}

TEST(ProjectorData, ParallelGenerationDoesNotDependOnThreads) {
  const ServerParams sp;
  const PlayerType type = PlayerType::default_type(sp);
  auto make = [&] { return std::make_unique<ProjectorEpisodeGenerator>(sp, type); };
  ParallelGenerationStats s1, s2;
  const Dataset a = generate_patterns(make, 3000, 5, 1, &s1);
  const Dataset b = generate_patterns(make, 3000, 5, 2, &s2);
  EXPECT_GE(a.size(), 3000);
  EXPECT_EQ(a.x, b.x);
  EXPECT_EQ(a.y, b.y);
  EXPECT_EQ(a.episode, b.episode);
  EXPECT_EQ(s1.episodes, s2.episodes);
  std::printf("[data] %ld patterns from %ld episodes identical on 1 and 2 threads\n",
              static_cast<long>(a.size()), static_cast<long>(s1.episodes));
}

}  // namespace
}  // namespace unison::predictor
