#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "unison/learning/projector_data.hpp"
#include "unison/predictor/drive.hpp"

namespace unison::predictor {
namespace {

PlayerState standing_at(Vec2 pos, Angle body, const ServerParams& sp) {
  PlayerState p;
  p.id = PlayerId{Side::Left, 1};
  p.pos = pos;
  p.body = body;
  p.stamina = sp.stamina_max;
  return p;
}

struct Fixture : ::testing::Test {
  ServerParams sp;
  PlayerType type = PlayerType::default_type(sp);
  ProjectorEpisode run(const PlayerState& s, const TargetState& t, Rng& rng) {
    return run_projector_episode(sp, type, s, t, rng);
  }
  bool reached_at_end(const ProjectorEpisode& ep) {
    const std::span<const PlayerType> types(&type, 1);
    skills::SkillContext c{sim::SimParams{sp, types}, ep.states.back(), BallState{}, PlayMode::PlayOn};
    return state_reached(c, ep.target);
  }
};

TEST_F(Fixture, StraightRunToStandingTargetNoiseFree) {
  ZeroNoiseRng rng;
  const ProjectorEpisode ep = run(standing_at({0, 0}, Angle{}, sp), TargetState{{10, 0}, Angle{}, 0.0}, rng);
  ASSERT_TRUE(ep.reached);
  EXPECT_TRUE(reached_at_end(ep));
  // 1 m/cycle top speed after ~3 cycles of acceleration: about 12 cycles, never fewer than 10.
  EXPECT_GE(ep.cycles(), 10);
  EXPECT_LE(ep.cycles(), 16);
  EXPECT_LT(ep.states.back().pos.dist({10, 0}), 0.5 + ep.states.back().vel.length());
  std::printf("[drive] 10 m straight, noise-free: %d cycles, end at (%.2f, %.2f)\n", ep.cycles(),
              ep.states.back().pos.x, ep.states.back().pos.y);
}

TEST_F(Fixture, TargetBehindNeedsTurnsAndMoreTime) {
  ZeroNoiseRng rng;
  const auto ahead = run(standing_at({0, 0}, Angle{}, sp), TargetState{{10, 0}, Angle{}, 0.0}, rng);
  const auto behind = run(standing_at({0, 0}, Angle{}, sp), TargetState{{-10, 0}, Angle::deg(180), 0.0}, rng);
  const auto turn_at_end =
      run(standing_at({0, 0}, Angle{}, sp), TargetState{{10, 0}, Angle::deg(180), 0.0}, rng);
  ASSERT_TRUE(ahead.reached && behind.reached && turn_at_end.reached);
  EXPECT_GT(behind.cycles(), ahead.cycles());
  EXPECT_GT(turn_at_end.cycles(), ahead.cycles());
  std::printf("[drive] noise-free: ahead %d, behind %d, ahead + turn round %d cycles\n", ahead.cycles(),
              behind.cycles(), turn_at_end.cycles());
}

TEST_F(Fixture, MovingTargetsAreReachedWithTheirSpeedAndOrientation) {
  ZeroNoiseRng rng;
  const TargetState targets[] = {
      {{15, 0}, Angle{}, 0.3}, {{10, 10}, Angle{}, 0.25}, {{-5, 8}, Angle::deg(-90), 0.2}};
  for (const TargetState& t : targets) {
    const auto ep = run(standing_at({0, 0}, Angle{}, sp), t, rng);
    ASSERT_TRUE(ep.reached) << t.pos.x << "," << t.pos.y;
    EXPECT_TRUE(reached_at_end(ep));
    const PlayerState& end = ep.states.back();
    EXPECT_GE(end.vel.dot(Vec2::polar(1.0, t.body)), t.speed - DriveParams{}.speed_tolerance);
    EXPECT_LE(std::fabs((end.body - t.body).deg()), DriveParams{}.angle_tolerance_deg);
    EXPECT_LT(end.pos.dist(t.pos), 1.0);
    std::printf("[drive] moving target (%.0f, %.0f) %.0f deg %.2f m/cycle: %d cycles, end speed %.2f\n",
                t.pos.x, t.pos.y, t.body.deg(), t.speed, ep.cycles(), end.vel.length());
  }
}

TEST_F(Fixture, RandomEpisodesWithServerNoiseReachTheirTargets) {
  ProjectorEpisodeGenerator gen(sp, type);
  SeededRng rng(3);
  int reached = 0, n = 400, moving = 0;
  double cycles = 0;
  for (int i = 0; i < n; ++i) {
    const PlayerState s = gen.random_start(rng);
    const TargetState t = gen.random_target(s.pos, rng);
    moving += t.speed > 0 ? 1 : 0;
    const auto ep = run(s, t, rng);
    if (ep.reached) {
      ++reached;
      cycles += ep.cycles();
      EXPECT_TRUE(reached_at_end(ep));
    }
  }
  EXPECT_GE(reached, n * 99 / 100);
  EXPECT_GT(moving, n / 3);
  std::printf(
      "[drive] %d random episodes with player_rand %.2f (%d moving targets): %d reached, mean %.1f cycles\n",
      n, sp.player_rand, moving, reached, cycles / std::max(1, reached));
}

}  // namespace
}  // namespace unison::predictor
