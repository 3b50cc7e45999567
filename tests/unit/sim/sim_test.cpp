// core/sim properties: closed forms agree with stepping, noise semantics, collision invariants,
// the formulas the README of the golden traces quotes, and determinism of a 22-player step.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "unison/sim/closed_form.hpp"
#include "unison/sim/world.hpp"

namespace {

using namespace unison;
using namespace unison::sim;

ServerParams noiseless() {
  ServerParams sp;
  sp.ball_rand = 0;
  sp.player_rand = 0;
  sp.kick_rand = 0;
  sp.tackle_rand_factor = 0;
  return sp;
}

TEST(ClosedForm, BallPositionAfterMatchesStepping) {
  const ServerParams sp = noiseless();
  SeededRng gen(42);
  ZeroNoiseRng rng;
  int checked = 0;
  for (int trial = 0; trial < 200; ++trial) {
    BallState b;
    b.pos = {gen.uniform(-40, 40), gen.uniform(-25, 25)};
    b.vel = Vec2::polar(gen.uniform(0, 3), Angle::deg(gen.uniform(-180, 180)));
    const BallState start = b;
    for (int n = 1; n <= 40; ++n) {
      move_ball(b, sp, rng);
      const Vec2 cf = ball_position_after(start, n, sp.ball_decay);
      // Away from the goal posts stepping is the geometric series (up to summation rounding).
      if (std::fabs(b.pos.x) > 50) break;
      ASSERT_NEAR(cf.x, b.pos.x, 1e-9) << "n=" << n;
      ASSERT_NEAR(cf.y, b.pos.y, 1e-9);
      const Vec2 cv = ball_velocity_after(start, n, sp.ball_decay);
      ASSERT_NEAR(cv.x, b.vel.x, 1e-12);
      ++checked;
    }
  }
  std::printf("ball closed form checked at %d (trial, cycle) points\n", checked);
}

TEST(ClosedForm, CyclesForBallToTravel) {
  const double d = 0.94;
  for (double speed : {0.5, 1.0, 2.0, 3.0}) {
    EXPECT_FALSE(cycles_for_ball_to_travel(speed, ball_final_distance(speed, d) + 0.01, d).has_value());
    for (double dist = 0.1; dist < ball_final_distance(speed, d) - 0.01; dist += 0.37) {
      const auto n = cycles_for_ball_to_travel(speed, dist, d);
      ASSERT_TRUE(n.has_value());
      EXPECT_GE(ball_travel_distance(speed, *n, d), dist);
      EXPECT_LT(ball_travel_distance(speed, *n - 1, d), dist);
      EXPECT_NEAR(ball_travel_distance(ball_speed_for_distance(dist, *n, d), *n, d), dist, 1e-9);
    }
  }
}

TEST(ClosedForm, PlayerDashDistanceMatchesStepping) {
  const ServerParams sp = noiseless();
  std::vector<PlayerType> types{PlayerType::default_type(sp)};
  const SimParams prm{sp, types};
  ZeroNoiseRng rng;
  WorldState w;
  w.mode = PlayMode::PlayOn;
  w.ball.pos = {-50, -30};
  PlayerState p;
  p.id = {Side::Left, 1};
  p.pos = {-30, 10};
  w.players.push_back(p);
  for (int n = 1; n <= 30; ++n) {
    PlayerCommands c{0, BodyCommand{Dash{100.0, 0.0, {}, {}}}, {}};
    step(w, std::span(&c, 1), prm, rng);
    EXPECT_NEAR(w.players[0].pos.x - (-30.0), player_dash_distance(types[0], sp, n), 1e-9) << n;
  }
  const auto n = cycles_for_player_to_reach(types[0], sp, 10.0);
  ASSERT_TRUE(n.has_value());
  EXPECT_GE(player_dash_distance(types[0], sp, *n), 10.0);
  EXPECT_LT(player_dash_distance(types[0], sp, *n - 1), 10.0);
}

TEST(Noise, ZeroNoiseRngGivesTheNoiselessResult) {
  // With the default (noisy) parameters, ZeroNoiseRng must reproduce the zero-parameter physics.
  ServerParams noisy;  // ball_rand 0.05, player_rand 0.1, kick_rand 0.1
  const ServerParams quiet = noiseless();
  std::vector<PlayerType> tn{PlayerType::default_type(noisy)}, tq{PlayerType::default_type(quiet)};
  tn[0].kick_rand = 0.1;
  ZeroNoiseRng rng;
  auto run = [&](const ServerParams& sp, std::vector<PlayerType>& types) {
    const SimParams prm{sp, types};
    WorldState w;
    w.mode = PlayMode::PlayOn;
    PlayerState p;
    p.id = {Side::Left, 1};
    w.players.push_back(p);
    w.ball.pos = {0.6, 0.1};
    std::vector<PlayerCommands> cmds{{0, BodyCommand{Kick{80, 20}}, {}}};
    step(w, cmds, prm, rng);
    cmds = {{0, BodyCommand{Dash{100, 30.0, {}, {}}}, {}}};
    for (int i = 0; i < 5; ++i) step(w, cmds, prm, rng);
    cmds = {{0, BodyCommand{Turn{60}}, {}}};
    step(w, cmds, prm, rng);
    return w;
  };
  const WorldState a = run(noisy, tn);
  const WorldState b = run(quiet, tq);
  EXPECT_EQ(a.ball.pos, b.ball.pos);
  EXPECT_EQ(a.players[0].pos, b.players[0].pos);
  EXPECT_EQ(a.players[0].body, b.players[0].body);
}

TEST(Noise, BallNoiseIsBoundedByBallRand) {
  ServerParams sp;  // ball_rand 0.05
  SeededRng rng(7);
  int n = 0;
  for (int i = 0; i < 500; ++i) {
    BallState b;
    b.vel = Vec2::polar(2.0, Angle::deg(i));
    BallState q = b;
    move_ball(b, sp, rng);
    ZeroNoiseRng z;
    move_ball(q, sp, z);
    // Noise is added to vel before the move: |dpos| <= ball_rand * |v|.
    EXPECT_LE(b.pos.dist(q.pos), sp.ball_rand * 2.0 + 1e-12);
    n += b.pos != q.pos;
  }
  EXPECT_GT(n, 400);  // it is really random
}

TEST(Formulas, DashRatesAndDirections) {
  const ServerParams sp;
  EXPECT_DOUBLE_EQ(dash_dir_rate(0, sp), 1.0);
  EXPECT_DOUBLE_EQ(dash_dir_rate(90, sp), sp.side_dash_rate);
  EXPECT_DOUBLE_EQ(dash_dir_rate(-90, sp), sp.side_dash_rate);
  EXPECT_DOUBLE_EQ(dash_dir_rate(180, sp), sp.back_dash_rate);
  EXPECT_NEAR(dash_dir_rate(45, sp), 0.7, 1e-12);
  EXPECT_EQ(normalize_dash_dir(12.4, sp), 12.0);
  EXPECT_EQ(normalize_dash_dir(47.5, sp), 48.0);  // rint: to even? 47.5 -> 48
  EXPECT_EQ(normalize_dash_dir(200, sp), 180.0);
  EXPECT_EQ(normalize_dash_power(-100, sp), 0.0);
}

TEST(Formulas, TackleFailProbabilityAsQuotedByTheTraces) {
  const ServerParams sp;
  PlayerState p;
  auto pf = [&](double x, double y) { return tackle_fail_probability(p, {x, y}, sp, false); };
  EXPECT_NEAR(*pf(0.5, 0), 0.000244, 1e-6);
  EXPECT_NEAR(*pf(0.7, 0.3), 0.00203, 1e-5);
  EXPECT_NEAR(*pf(1.0, -0.4), 0.0167, 1e-4);
  EXPECT_NEAR(*pf(2.1, 0), 1.34, 0.01);
  EXPECT_FALSE(pf(-0.5, 0).has_value());  // behind, tackle_back_dist 0: fault
  const Vec2 a = tackle_accel(p, {0.5, 0}, 0, sp);
  EXPECT_NEAR(a.x, 2.7, 1e-12);
}

TEST(Formulas, CatchArea) {
  const ServerParams sp;
  const PlayerType t = PlayerType::default_type(sp);
  PlayerState g;
  g.goalie = true;
  EXPECT_EQ(catch_probability(g, {1.0, 0}, 0, t, sp), 1.0);
  EXPECT_EQ(catch_probability(g, {1.3, 0}, 0, t, sp), 0.0);
  EXPECT_EQ(catch_probability(g, {0.5, 0.8}, 0, t, sp), 0.0);
  EXPECT_EQ(catch_probability(g, {0.5, 0.8}, 58, t, sp), 1.0);
  EXPECT_EQ(catch_probability(g, {-0.7, 0}, 180, t, sp), 0.0);  // clamped to max_catch_angle 90
}

TEST(Collisions, NoOverlapAfterResolution) {
  const ServerParams sp = noiseless();
  std::vector<PlayerType> types{PlayerType::default_type(sp)};
  SeededRng gen(3);
  int overlaps_before = 0, residual = 0;
  for (int trial = 0; trial < 200; ++trial) {
    std::vector<PlayerState> ps(6);
    for (std::size_t i = 0; i < ps.size(); ++i) {
      ps[i].id = {i < 3 ? Side::Left : Side::Right, static_cast<Unum>(i % 3 + 1)};
      ps[i].pos = {gen.uniform(-1.5, 1.5), gen.uniform(-1.5, 1.5)};
      ps[i].vel = {gen.uniform(-1, 1), gen.uniform(-1, 1)};
    }
    BallState b;
    b.pos = {gen.uniform(-1, 1), gen.uniform(-1, 1)};
    for (std::size_t i = 0; i < ps.size(); ++i)
      for (std::size_t j = i + 1; j < ps.size(); ++j) overlaps_before += ps[i].pos.dist(ps[j].pos) < 0.6;
    resolve_collisions(ps, b, types, sp, PlayMode::PlayOn, std::nullopt, gen);
    // rcssserver stops after 10 passes and moves each object to the MEAN of its separated
    // positions, so a dense crowd can keep a small residual overlap (here: > 1 mm in < 10%).
    for (std::size_t i = 0; i < ps.size(); ++i)
      for (std::size_t j = i + 1; j < ps.size(); ++j) {
        const double d = ps[i].pos.dist(ps[j].pos);
        ASSERT_GE(d, 0.6 - 0.05);
        residual += d < 0.6 - 1e-3;
      }
  }
  EXPECT_GT(overlaps_before, 100);
  EXPECT_LT(residual, overlaps_before / 10);
  std::printf("collisions: %d overlapping pairs before, %d with a residual overlap after\n", overlaps_before,
              residual);
}

TEST(Collisions, HeadOnVelocitiesReverseAndShrink) {
  const ServerParams sp = noiseless();
  std::vector<PlayerType> types{PlayerType::default_type(sp)};
  ZeroNoiseRng rng;
  std::vector<PlayerState> ps(2);
  ps[0].pos = {-0.2, 0};
  ps[0].vel = {0.5, 0};
  ps[1].id.side = Side::Right;
  ps[1].pos = {0.2, 0};
  ps[1].vel = {-0.5, 0};
  BallState b;
  b.pos = {10, 10};
  ASSERT_TRUE(resolve_collisions(ps, b, types, sp, PlayMode::PlayOn, std::nullopt, rng));
  EXPECT_NEAR(ps[0].vel.x, -0.05, 1e-12);
  EXPECT_NEAR(ps[1].vel.x, 0.05, 1e-12);
  EXPECT_NEAR(ps[1].pos.x - ps[0].pos.x, 0.6, 1e-6);
  EXPECT_NEAR(ps[0].pos.x + ps[1].pos.x, 0.0, 1e-12);  // symmetric about the midpoint
}

TEST(Step, TwentyTwoPlayersAreDeterministic) {
  const ServerParams sp;  // with noise: the same seed gives the same match
  std::vector<PlayerType> types{PlayerType::default_type(sp)};
  const SimParams prm{sp, types};
  auto run = [&](std::uint64_t seed) {
    SeededRng rng(seed);
    WorldState w;
    w.mode = PlayMode::PlayOn;
    for (int i = 0; i < 22; ++i) {
      PlayerState p;
      p.id = {i < 11 ? Side::Left : Side::Right, i % 11 + 1};
      p.pos = {-20.0 + 2.0 * i, (i % 5) - 2.0};
      p.body = Angle::deg(i * 33.0);
      w.players.push_back(p);
    }
    std::vector<PlayerCommands> cmds;
    for (int t = 0; t < 100; ++t) {
      cmds.clear();
      for (std::size_t i = 0; i < 22; ++i) {
        if ((t + i) % 7 == 0) {
          cmds.push_back({i, BodyCommand{Turn{30.0}}, TurnNeck{10.0}});
        } else {
          cmds.push_back({i, BodyCommand{Dash{100.0, (i % 3) * 45.0, {}, {}}}, {}});
        }
      }
      step(w, cmds, prm, rng);
    }
    return w;
  };
  const WorldState a = run(5), b = run(5), c = run(6);
  EXPECT_EQ(a.players, b.players);
  EXPECT_EQ(a.ball, b.ball);
  EXPECT_NE(a.players, c.players);
  EXPECT_EQ(a.time, 100);
  for (const PlayerState& p : a.players) {
    EXPECT_GE(p.stamina, 0.0);
    EXPECT_LE(p.stamina, sp.stamina_max);
    EXPECT_LE(p.vel.length(), sp.player_speed_max * sp.player_decay + 1e-9 + 0.2);
  }
}

TEST(Step, BeforeKickOffNothingMovesButStaminaIsUsed) {
  const ServerParams sp = noiseless();
  std::vector<PlayerType> types{PlayerType::default_type(sp)};
  const SimParams prm{sp, types};
  ZeroNoiseRng rng;
  WorldState w;
  PlayerState p;
  p.id = {Side::Left, 1};
  p.pos = {-10, 0};
  w.players.push_back(p);
  PlayerCommands c{0, BodyCommand{Dash{100, {}, {}, {}}}, {}};
  step(w, std::span(&c, 1), prm, rng);
  EXPECT_EQ(w.players[0].pos, (Vec2{-10, 0}));
  EXPECT_EQ(w.players[0].vel, (Vec2{}));
  EXPECT_EQ(w.players[0].stamina, 8000 - 100 + 45);
  EXPECT_EQ(w.players[0].counts.dash, 1);
  EXPECT_EQ(w.time, 0);
  // move works before kick-off, in own-side coordinates (right side mirrored)
  c.body = BodyCommand{Move{-20, 5}};
  step(w, std::span(&c, 1), prm, rng);
  EXPECT_EQ(w.players[0].pos, (Vec2{-20, 5}));
}

}  // namespace
