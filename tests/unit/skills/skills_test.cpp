// Every skill in core/sim scenarios: the skills' commands are stepped with the noise-free physics
// and the outcome is checked against what the skill promised.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include "unison/base/rng.hpp"
#include "unison/geom/shapes.hpp"
#include "unison/model/pitch.hpp"
#include "unison/sim/physics.hpp"
#include "unison/skills/skills.hpp"

namespace unison::skills {
namespace {

struct Fixture {
  ServerParams sp{};
  std::vector<PlayerType> types{PlayerType::default_type(ServerParams{})};
  SkillContext ctx() {
    SkillContext c{sim::SimParams{sp, types}, {}, {}, PlayMode::PlayOn};
    c.self.id = PlayerId{Side::Left, 5};
    return c;
  }
};

double kickable_r(const SkillContext& c) { return c.type().kickable_area(c.sp().ball_size); }

TEST(Skills, KickToReachesTheTargetAtTheAskedSpeed) {
  Fixture f;
  SeededRng rng(11);
  int cases = 0, reached = 0, single = 0, two = 0, best_effort = 0;
  double worst_miss = 0, worst_speed = 0;
  for (int i = 0; i < 400; ++i) {
    SkillContext c = f.ctx();
    c.self.pos = {rng.uniform(-30, 30), rng.uniform(-20, 20)};
    c.self.body = Angle::deg(rng.uniform(-180, 180));
    const double r = rng.uniform(0.45, kickable_r(c) - 0.05);
    c.ball.pos = c.self.pos + Vec2::polar(r, Angle::deg(rng.uniform(-180, 180)));
    c.ball.vel = Vec2::polar(rng.uniform(0, 0.5), Angle::deg(rng.uniform(-180, 180)));
    const Vec2 target = c.ball.pos + Vec2::polar(rng.uniform(8, 25), Angle::deg(rng.uniform(-180, 180)));
    // Fast enough to roll past the target (a slower ball stops short of it by design).
    const double speed = rng.uniform(std::min(2.9, std::max(1.0, target.dist(c.ball.pos) * 0.06 + 0.3)), 3.0);
    std::optional<KickPlan> plan;
    int kicks = 0;
    bool final_kick = false;
    for (; kicks < 4 && !final_kick; ++kicks) {
      plan = kick_to(c, target, speed);
      ASSERT_TRUE(plan) << "case " << i << " kick " << kicks;
      final_kick = plan->kicks == 1;
      if (std::getenv("SK_DEBUG"))
        std::printf(
            "case %d kick %d: kicks %d speed %.3f reaches %d ball (%.2f,%.2f) v (%.2f,%.2f) self "
            "(%.2f,%.2f)\n",
            i, kicks, plan->kicks, plan->speed, plan->reaches_speed, c.ball.pos.x, c.ball.pos.y, c.ball.vel.x,
            c.ball.vel.y, c.self.pos.x, c.self.pos.y);
      simulate_cycle(c, BodyCommand{plan->first});
    }
    ++cases;
    kicks == 1 ? ++single : ++two;
    const double launched = c.ball.vel.length() / f.sp.ball_decay;
    if (!plan->reaches_speed) {
      ++best_effort;
      EXPECT_NEAR(launched, plan->speed, 0.05);
    } else {
      worst_speed = std::max(worst_speed, std::fabs(launched - speed));
      EXPECT_NEAR(launched, speed, 0.05) << "case " << i;
    }
    // Closest approach of the rolling ball to the target.
    double miss = c.ball.pos.dist(target);
    BallState b = c.ball;
    ZeroNoiseRng z;
    for (int k = 0; k < 80; ++k) {
      const Vec2 from = b.pos;
      sim::move_ball(b, f.sp, z);
      const Segment seg{from, b.pos};
      miss = std::min(miss, seg.dist(target));
    }
    const Vec2 d = (target - c.ball.pos);
    const double lateral = std::fabs(d.cross(c.ball.vel.with_length(1.0)));
    // At the asked speed the ball passes the target; a best-effort kick is checked for direction.
    const double err = plan->reaches_speed ? miss : lateral;
    worst_miss = std::max(worst_miss, err);
    if (std::getenv("SK_DEBUG") && err >= 1.0)
      std::printf(
          "case %d: target (%.2f,%.2f) ball after (%.2f,%.2f) v (%.3f,%.3f) launched %.3f miss %.3f lateral "
          "%.3f\n",
          i, target.x, target.y, c.ball.pos.x, c.ball.pos.y, c.ball.vel.x, c.ball.vel.y, launched, miss,
          lateral);
    EXPECT_LT(err, 1.0) << "case " << i;
    if (err < 1.0) ++reached;
  }
  std::printf(
      "kick_to: %d cases, %d within 1 m of the target (worst %.3f m), %d single-kick, %d two-kick, %d at the "
      "best reachable speed; worst speed error %.4f m/cycle\n",
      cases, reached, worst_miss, single, two, best_effort, worst_speed);
  EXPECT_GT(two, 10);
  EXPECT_LT(best_effort, cases / 4);
}

TEST(Skills, InterceptPredictionEqualsTheCyclesTheSimulationTakes) {
  Fixture f;
  SeededRng rng(5);
  int cases = 0, equal = 0, found = 0;
  long total = 0;
  for (int i = 0; i < 200; ++i) {
    SkillContext c = f.ctx();
    c.self.pos = {rng.uniform(-20, 20), rng.uniform(-15, 15)};
    c.self.body = Angle::deg(rng.uniform(-180, 180));
    c.self.vel = Vec2::polar(rng.uniform(0, 0.4), Angle::deg(rng.uniform(-180, 180)));
    c.ball.pos = c.self.pos + Vec2::polar(rng.uniform(3, 25), Angle::deg(rng.uniform(-180, 180)));
    c.ball.vel = Vec2::polar(rng.uniform(0, 2.0), Angle::deg(rng.uniform(-180, 180)));
    const auto plan = plan_intercept(c);
    ++cases;
    if (!plan) continue;
    ++found;
    int taken = 0;
    while (!sim::ball_kickable(c.self, c.ball, c.type(), c.sp()) && taken < 100) {
      const auto p = plan_intercept(c);
      ASSERT_TRUE(p) << "case " << i << " lost the plan at cycle " << taken;
      simulate_cycle(c, p->first);
      ++taken;
    }
    total += taken;
    if (taken == plan->cycles) ++equal;
    EXPECT_EQ(taken, plan->cycles) << "case " << i;
  }
  std::printf("intercept: %d cases, %d with a plan, predicted == simulated cycles in %d (mean %.1f cycles)\n",
              cases, found, equal, found ? static_cast<double>(total) / found : 0.0);
  EXPECT_GT(found, cases * 3 / 4);
}

TEST(Skills, GoToPointAndPose) {
  Fixture f;
  SeededRng rng(3);
  int ok = 0;
  long cycles = 0;
  for (int i = 0; i < 100; ++i) {
    SkillContext c = f.ctx();
    c.self.pos = {rng.uniform(-40, 40), rng.uniform(-25, 25)};
    c.self.body = Angle::deg(rng.uniform(-180, 180));
    const Vec2 target = c.self.pos + Vec2::polar(rng.uniform(1, 30), Angle::deg(rng.uniform(-180, 180)));
    const Angle body = Angle::deg(rng.uniform(-180, 180));
    int n = 0;
    for (; n < 120; ++n) {
      auto cmd = go_to_pose(c, target, body, 0.5, 10.0);
      if (!cmd) break;
      simulate_cycle(c, cmd);
    }
    cycles += n;
    EXPECT_LT(n, 120);
    EXPECT_LT((c.self.pos + c.self.vel).dist(target), 0.5);
    EXPECT_LT(std::fabs((c.self.body - body).deg()), 10.0 + 1e-9);
    ++ok;
  }
  std::printf("go_to_pose: %d cases reached within 0.5 m / 10 deg, mean %.1f cycles\n", ok, cycles / 100.0);
}

TEST(Skills, HoldStopDribble) {
  Fixture f;
  SeededRng rng(9);
  int held = 0, stopped = 0;
  for (int i = 0; i < 100; ++i) {
    SkillContext c = f.ctx();
    c.self.pos = {rng.uniform(-30, 30), rng.uniform(-20, 20)};
    c.self.body = Angle::deg(rng.uniform(-180, 180));
    c.ball.pos = c.self.pos + Vec2::polar(rng.uniform(0.45, 1.0), Angle::deg(rng.uniform(-180, 180)));
    c.ball.vel = Vec2::polar(rng.uniform(0, 0.6), Angle::deg(rng.uniform(-180, 180)));
    const Vec2 threat = c.self.pos + Vec2::polar(3.0, Angle::deg(rng.uniform(-180, 180)));
    SkillContext h = c;
    auto k = hold_ball(h, threat);
    ASSERT_TRUE(k);
    simulate_cycle(h, BodyCommand{*k});
    if (sim::ball_kickable(h.self, h.ball, h.type(), h.sp())) ++held;
    SkillContext s = c;
    if (auto st = stop_ball(s)) {
      simulate_cycle(s, BodyCommand{*st});
      EXPECT_LT(s.ball.vel.length(), 1e-6);
      ++stopped;
    }
  }
  std::printf("hold_ball kept the ball kickable in %d/100 cases; stop_ball stopped it in %d/100\n", held,
              stopped);
  EXPECT_GE(held, 95);
  EXPECT_GE(stopped, 80);

  // Dribble 40 cycles towards a point 30 m away: the player advances with the ball.
  SkillContext c = f.ctx();
  c.self.pos = {-10, 0};
  c.ball.pos = {-9.4, 0};
  const Vec2 target{20, 10};
  double max_gap = 0;
  for (int n = 0; n < 40; ++n) {
    simulate_cycle(c, dribble(c, target));
    max_gap = std::max(max_gap, c.self.pos.dist(c.ball.pos));
  }
  const Vec2 start{-10, 0};
  const double advanced = start.dist(target) - c.self.pos.dist(target);
  std::printf("dribble: 40 cycles, player advanced %.1f m towards the target, ball at most %.2f m away\n",
              advanced, max_gap);
  EXPECT_GT(advanced, 15.0);
  EXPECT_LT(max_gap, 4.0);
}

TEST(Skills, PassShootClear) {
  Fixture f;
  SkillContext c = f.ctx();
  c.self.pos = {30, 5};
  c.self.body = Angle::deg(0);
  c.ball.pos = {30.7, 5};
  // Shoot past a goalie standing at the top half: the ball crosses the goal line inside the posts.
  const Vec2 goalie{51, -3};
  SkillContext s = c;
  for (int k = 0; k < 3; ++k) {
    auto p = shoot(s, Side::Left, goalie);
    if (!p) break;
    simulate_cycle(s, BodyCommand{p->first});
    if (p->kicks == 1) break;
  }
  ZeroNoiseRng z;
  BallState b = s.ball;
  while (b.pos.x < 52.5 && b.vel.length() > 0.05) sim::move_ball(b, f.sp, z);
  std::printf("shoot: ball crosses x=52.5 at y=%.2f (goalie at y=-3)\n", b.pos.y);
  EXPECT_GE(b.pos.x, 52.5);
  EXPECT_LT(std::fabs(b.pos.y), f.sp.goal_width / 2);
  EXPECT_GT(b.pos.y, 0.0);

  // A pass of 20 m arrives with about the wanted end speed.
  SkillContext p = c;
  const Vec2 mate{30.7, 25};
  for (int k = 0; k < 3; ++k) {
    auto plan = pass(p, mate);
    ASSERT_TRUE(plan);
    simulate_cycle(p, BodyCommand{plan->first});
    if (plan->kicks == 1) break;
  }
  b = p.ball;
  double best = 1e9, v_at = 0;
  for (int k = 0; k < 60; ++k) {
    if (b.pos.dist(mate) < best) best = b.pos.dist(mate), v_at = b.vel.length();
    sim::move_ball(b, f.sp, z);
  }
  std::printf("pass: 20 m, closest %.2f m to the receiver, speed there %.2f m/cycle (wanted %.2f)\n", best,
              v_at, SkillParams{}.pass_end_speed);
  EXPECT_LT(best, 1.0);
  EXPECT_NEAR(v_at, SkillParams{}.pass_end_speed, 0.25);

  SkillContext cl = c;
  auto plan = clear_ball(cl, Side::Right);
  ASSERT_TRUE(plan);
  simulate_cycle(cl, BodyCommand{plan->first});
  EXPECT_LT(cl.ball.vel.x, 0.0);  // the right team clears towards -x
}

TEST(Skills, TackleCatchGoalieNeckView) {
  Fixture f;
  SkillContext c = f.ctx();
  c.self.pos = {0, 0};
  c.self.body = Angle::deg(0);
  c.ball.pos = {1.2, 0.1};
  auto t = tackle(c, {20, 0});
  ASSERT_TRUE(t);
  SkillContext s = c;
  simulate_cycle(s, BodyCommand{*t});
  EXPECT_GT(s.ball.vel.x, 0.5);
  c.ball.pos = {-1.0, 0};  // behind: tackle_back_dist 0 -> always fails
  EXPECT_FALSE(tackle(c, {20, 0}));

  SkillContext g = f.ctx();
  g.self.goalie = true;
  g.self.pos = {-50, 0};
  g.self.body = Angle::deg(0);
  g.ball.pos = {-49.3, 0.3};
  EXPECT_TRUE(goalie_catch(g));
  g.ball.pos = {-47, 0};
  EXPECT_FALSE(goalie_catch(g));
  g.mode = PlayMode::KickInLeft;
  g.ball.pos = {-49.3, 0.3};
  EXPECT_FALSE(goalie_catch(g));
  for (Vec2 ball : {Vec2{0, 0}, Vec2{-40, 20}, Vec2{-50, -30}, Vec2{-60, 0}}) {
    const Vec2 p = goalie_position(ball, Side::Left);
    EXPECT_LT(p.x, -46.0);
    EXPECT_GT(p.x, -52.5);
    EXPECT_LE(std::fabs(p.y), 8.0);
    const Vec2 q = goalie_position(-1.0 * ball, Side::Right);
    EXPECT_NEAR(q.x, -p.x, 1e-9);
  }

  SkillContext n = f.ctx();
  n.self.body = Angle::deg(30);
  const Vec2 point{5, 5};
  auto tn = neck_to_point(n, n.self.body, point);
  SkillContext n2 = n;
  sim::WorldState w;
  w.mode = PlayMode::PlayOn;
  w.players.push_back(n2.self);
  sim::apply_command(w, 0, tn, n2.prm);
  const Angle head = w.players[0].body + w.players[0].neck;
  EXPECT_NEAR((head - point.dir()).deg(), 0.0, 1e-6);
  EXPECT_EQ(choose_view_width(std::nullopt, 0), ViewWidth::Wide);
  EXPECT_EQ(choose_view_width(5.0, 0), ViewWidth::Narrow);
  EXPECT_EQ(choose_view_width(30.0, 1), ViewWidth::Normal);
  // A ball someone can kick next step is watched every cycle up to kWatchKickDist.
  EXPECT_EQ(choose_view_width(30.0, 1, true), ViewWidth::Narrow);
  EXPECT_EQ(choose_view_width(kWatchKickDist + 1.0, 1, true), ViewWidth::Normal);
  EXPECT_EQ(choose_view_width(30.0, 6, true), ViewWidth::Wide);
}

}  // namespace
}  // namespace unison::skills
