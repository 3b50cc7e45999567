// Each referee rule on a hand-built Match, against what rcssserver 19 did in
// fixtures/rcssserver-19/golden/referee (placements and messages quoted per test).
#include <gtest/gtest.h>

#include <cstdio>
#include <memory>

#include "match_fixture.hpp"
#include "unison/server/match.hpp"
#include "unison/server/referee.hpp"

namespace unison::server {
namespace {

struct Fixture : testing::MatchFixture {
  explicit Fixture(ServerParams p = {}) : MatchFixture(p, 1, "GoldL", "GoldR") {}
  /// One server step (core/sim advance + referees); nothing moves unless placed.
  void step() { m->step(); }
  /// Teleports the ball from where it is to pos within one step (the referee sees the crossing).
  void ball_to(Vec2 pos) {
    const Vec2 from = m->ball().pos;
    m->step();
    m->set_prev_ball_pos(from);
    m->ball().pos = pos;
    m->run_referees();
  }
};

using Msgs = std::vector<std::string>;

// kick_in: l2 kicks the ball over y=+34 at x~0 -> kick_in_r, ball on the line, l2 (0,30) -> (0,24.55).
TEST(Referee, KickInAfterLastTouchAndClearance) {
  Fixture f;
  f.m->change_mode(PlayMode::PlayOn);
  f.messages();
  f.p(Side::Left, 2).pos = {0, 30};
  f.m->ball().pos = {0, 30.5};
  f.m->kick_taken(f.p(Side::Left, 2));
  f.ball_to({0, 33.5});
  f.ball_to({0.0, 34.9});
  EXPECT_EQ(f.m->mode(), PlayMode::KickInRight);
  EXPECT_DOUBLE_EQ(f.m->ball().pos.y, 34.0);
  EXPECT_EQ(f.messages(), Msgs{"kick_in_r"});
  f.step();                                            // clearance happens while the set play waits
  EXPECT_NEAR(f.p(Side::Left, 2).pos.y, 24.55, 2e-5);  // 9.15 + 0.3 + 1e-5 from the ball
  // r2 takes it -> play_on.
  f.m->kick_taken(f.p(Side::Right, 2));
  EXPECT_EQ(f.m->mode(), PlayMode::PlayOn);
}

// out_untouched_touchline: nobody touched -> drop_ball and play_on at the crossing point.
TEST(Referee, UntouchedBallOverTouchLineIsDropBall) {
  Fixture f;
  f.m->change_mode(PlayMode::PlayOn);
  f.messages();
  f.m->ball().pos = {0, 33};
  f.ball_to({0, 35});
  EXPECT_EQ(f.messages(), (Msgs{"drop_ball", "play_on"}));
  EXPECT_EQ(f.m->ball().pos, (Vec2{0, 34}));
}

// corner_kick: l2 kicks over its own goal line -> corner_kick_r at (-51.5, 33).
// goal_kick: l2 over the opponent goal line -> goal_kick_r at (47, 9.16); untouched -> goal kick.
TEST(Referee, CornerAndGoalKick) {
  {
    Fixture f;
    f.m->change_mode(PlayMode::PlayOn);
    f.m->kick_taken(f.p(Side::Left, 2));
    f.m->ball().pos = {-52, 20};
    f.ball_to({-53, 20});
    EXPECT_EQ(f.m->mode(), PlayMode::CornerKickRight);
    EXPECT_EQ(f.m->ball().pos, (Vec2{-51.5, 33}));
  }
  {
    Fixture f;
    f.m->change_mode(PlayMode::PlayOn);
    f.m->kick_taken(f.p(Side::Left, 2));
    f.p(Side::Left, 2).pos = {45, 20};
    f.m->ball().pos = {52, 20};
    f.ball_to({53, 20});
    EXPECT_EQ(f.m->mode(), PlayMode::GoalKickRight);
    EXPECT_EQ(f.m->ball().pos, (Vec2{47, 9.16}));
    f.step();
    EXPECT_NEAR(f.p(Side::Left, 2).pos.y, 20.46, 1e-9);  // pushed out of the penalty area
    // The goalie kicks: still goal_kick_r until the ball leaves the area.
    f.m->kick_taken(f.p(Side::Right, 1));
    EXPECT_EQ(f.m->mode(), PlayMode::GoalKickRight);
    f.ball_to({40, 9.16});
    EXPECT_EQ(f.m->mode(), PlayMode::GoalKickRight);
    f.ball_to({35, 9.16});
    EXPECT_EQ(f.m->mode(), PlayMode::PlayOn);
  }
  {
    Fixture f;  // untouched over the goal line
    f.m->change_mode(PlayMode::PlayOn);
    f.m->ball().pos = {52, 20};
    f.ball_to({53, 20});
    EXPECT_EQ(f.m->mode(), PlayMode::GoalKickRight);
  }
}

// goal_l: goal_l_1 heard at 7,0 (the goal_l mode only logged), 51 stoppage cycles with the
// clock stopped, kick_off_r at 7,51, then the clock moves on to 8; l2 (40,0) moved to (-9.45,0).
TEST(Referee, GoalAfterGoalAndKickOff) {
  Fixture f;
  f.m->change_mode(PlayMode::PlayOn);
  f.messages();
  f.p(Side::Left, 2).pos = {40, 0};
  f.m->kick_taken(f.p(Side::Left, 2));
  f.m->ball().pos = {52, 0};
  f.ball_to({53.8827, 0});
  const Cycle t = f.m->time();
  EXPECT_EQ(f.m->mode(), PlayMode::AfterGoalLeft);
  EXPECT_EQ(f.m->team(Side::Left).score, 1);
  EXPECT_EQ(f.messages(), Msgs{"goal_l_1"});
  for (int i = 0; i < 50; ++i) f.step();
  EXPECT_EQ(f.m->mode(), PlayMode::AfterGoalLeft);
  EXPECT_EQ(f.m->time(), t);  // the clock stood still
  f.step();
  EXPECT_EQ(f.m->mode(), PlayMode::KickOffRight);
  const auto ev = f.m->pending_events();
  ASSERT_EQ(ev.size(), 1u);
  EXPECT_EQ(ev[0].time, t);
  EXPECT_EQ(ev[0].stoppage, 51);
  EXPECT_EQ(f.m->time(), t + 1);  // the step that ends the stoppage advances the clock
  EXPECT_EQ(f.messages(), Msgs{"kick_off_r"});
  EXPECT_EQ(f.m->ball().pos, (Vec2{0, 0}));
  EXPECT_NEAR(f.p(Side::Left, 2).pos.x, -9.45, 1e-9);
  // A ball beside the post is no goal.
  Fixture g;
  g.m->change_mode(PlayMode::PlayOn);
  g.m->ball().pos = {52, 7.2};
  g.ball_to({53, 7.2});
  EXPECT_EQ(g.m->mode(), PlayMode::GoalKickRight);
}

// half_time_time_over: half_time=5 -> at 50 half_time + before_kick_off; kick_off_r next;
// at 100 time_up + time_over.
TEST(Referee, HalfTimeAndTimeOver) {
  ServerParams sp;
  sp.half_time = 5;
  sp.nr_extra_halfs = 0;
  sp.penalty_shoot_outs = false;
  Fixture f(sp);
  f.m->kick_off(Side::Left);
  f.m->change_mode(PlayMode::PlayOn);
  f.messages();
  while (f.m->time() < 50) f.step();
  EXPECT_EQ(f.messages(), (Msgs{"half_time", "before_kick_off"}));
  EXPECT_EQ(f.m->mode(), PlayMode::BeforeKickOff);
  EXPECT_EQ(f.m->kick_off_side(), Side::Right);
  for (int i = 0; i < 3; ++i) f.step();
  EXPECT_EQ(f.m->time(), 50);  // the clock waits before kick-off
  f.m->kick_off(f.m->kick_off_side());
  EXPECT_EQ(f.m->mode(), PlayMode::KickOffRight);
  f.m->change_mode(PlayMode::PlayOn);
  f.messages();
  while (!f.m->finished()) f.step();
  EXPECT_EQ(f.m->time(), 100);
  EXPECT_EQ(f.messages(), (Msgs{"time_up", "time_over"}));
  f.step();
  EXPECT_EQ(f.m->time(), 100);
}

TEST(Referee, ExtraHalvesWhenDrawn) {
  ServerParams sp;
  sp.half_time = 5;
  sp.extra_half_time = 2;
  sp.nr_extra_halfs = 2;
  sp.penalty_shoot_outs = false;  // else PenaltyRule takes over at 140
  Fixture f(sp);
  int halves = 0;
  while (!f.m->finished() && halves < 10) {
    if (f.m->mode() == PlayMode::BeforeKickOff) {
      f.m->kick_off(f.m->kick_off_side());
      f.m->change_mode(PlayMode::PlayOn);
      ++halves;
    }
    f.step();
  }
  EXPECT_EQ(halves, 4);
  EXPECT_EQ(f.m->time(), 140);
}

TEST(Referee, AutoModeKicksOffAfterKickOffWait) {
  ServerParams sp;
  sp.auto_mode = true;
  sp.kick_off_wait = 10;
  sp.connect_wait = 30;
  Fixture f(sp);
  // 2 v 2 players: not complete, so connect_wait applies first.
  int steps = 0;
  while (f.m->mode() == PlayMode::BeforeKickOff && steps < 100) {
    f.step();
    ++steps;
  }
  EXPECT_EQ(f.m->mode(), PlayMode::KickOffLeft);
  // Stadium::checkAutoMode: incomplete teams at time 0 count down connect_wait only.
  EXPECT_EQ(steps, 30);
  EXPECT_EQ(f.m->time(), 0);
}

// drop_ball_setplay_timeout: kick_in_l not taken for drop_ball_time -> drop_ball + play_on.
TEST(Referee, SetPlayTimeoutIsDropBall) {
  Fixture f;
  f.m->place_ball({10, -34});
  f.m->change_mode(PlayMode::KickInLeft);
  f.messages();
  for (int i = 0; i < 99; ++i) f.step();
  EXPECT_EQ(f.m->mode(), PlayMode::KickInLeft);
  f.step();
  EXPECT_EQ(f.messages(), (Msgs{"drop_ball", "play_on"}));
  EXPECT_EQ(f.m->ball().pos, (Vec2{10, -34}));
}

// free_kick_fault: the taker dashes and touches the ball again -> free_kick_fault_l, 30 cycles,
// free_kick_r. Two kicks without a dash are allowed.
TEST(Referee, FreeKickFault) {
  Fixture f;
  f.m->change_mode(PlayMode::FreeKickLeft);
  f.m->kick_taken(f.p(Side::Left, 2));
  EXPECT_EQ(f.m->mode(), PlayMode::PlayOn);
  f.m->kick_taken(f.p(Side::Left, 2));
  EXPECT_EQ(f.m->mode(), PlayMode::PlayOn);
  f.m->player_dashed(f.p(Side::Left, 2));
  f.m->kick_taken(f.p(Side::Left, 2));
  EXPECT_EQ(f.m->mode(), PlayMode::FreeKickFaultLeft);
  f.messages();
  for (int i = 0; i < 31; ++i) f.step();  // the fault at T,0 ends at T,31
  EXPECT_EQ(f.messages(), Msgs{"free_kick_r"});
  // After another player touched it, the taker may dash and kick again.
  f.m->kick_taken(f.p(Side::Right, 2));
  f.m->player_dashed(f.p(Side::Right, 2));
  f.m->ball_touched(f.p(Side::Left, 2));
  f.m->kick_taken(f.p(Side::Right, 2));
  EXPECT_EQ(f.m->mode(), PlayMode::PlayOn);
}

TEST(Referee, StuckBallIsDropBall) {
  Fixture f;
  f.m->change_mode(PlayMode::PlayOn);
  f.messages();
  for (int i = 0; i < 101; ++i) f.ball_to({1.0 + 0.01 * (i % 2), 1.0});
  EXPECT_EQ(f.messages(), (Msgs{"drop_ball", "play_on"}));
}

TEST(Referee, ModeSides) {
  EXPECT_EQ(mode_side(PlayMode::KickOffLeft), Side::Left);
  EXPECT_EQ(mode_side(PlayMode::GoalKickRight), Side::Right);
  EXPECT_EQ(mode_side(PlayMode::OffsideLeft), Side::Left);
  EXPECT_EQ(mode_side(PlayMode::IllegalDefenseRight), Side::Right);
  EXPECT_EQ(mode_side(PlayMode::PlayOn), Side::Neutral);
  EXPECT_EQ(mode_side(PlayMode::DropBall), Side::Neutral);
  int sided_count = 0;
  for (int i = 1; i < static_cast<int>(PlayMode::MAX); ++i) {
    const auto m = static_cast<PlayMode>(i);
    const Side s = mode_side(m);
    if (s == Side::Neutral) continue;
    ++sided_count;
    const std::string_view n = to_string(m);
    EXPECT_EQ(n.back(), side_char(s)) << n;
  }
  std::printf("referee: %d sided play modes checked against their _l/_r names\n", sided_count);
}

}  // namespace
}  // namespace unison::server

namespace unison::server {
namespace {

// goal_l, end to end through core/sim with noise off: l2 at (40,0) kicks (kick 100 0) the ball at
// (40.5,0) at time 1; the real server's fullstate showed the ball at 43.0891, 45.5229, 47.8106,
// 49.9611, 51.9825 and then goal_l at time 7 with the ball held at 53.8827.
TEST(RefereeWithPhysics, ShotIntoTheGoal) {
  ServerParams sp;
  sp.ball_rand = sp.player_rand = sp.kick_rand = 0.0;
  SeededRng rng(3);
  Match m(sp, rng);
  m.add_default_rules();
  m.add_player({Side::Left, 1}, true).pos = {-50, 0};
  auto& l2 = m.add_player({Side::Left, 2}, false);
  l2.pos = {40, 0};
  m.add_player({Side::Right, 1}, true).pos = {50, 15};
  m.place_ball({40.5, 0});
  m.change_mode(PlayMode::PlayOn);
  m.step();  // time 0 -> 1
  ASSERT_EQ(m.time(), 1);
  m.apply_command({Side::Left, 2}, Kick{100, 0});
  const double expect[] = {43.0891, 45.5229, 47.8106, 49.9611, 51.9825};
  for (double x : expect) {
    m.step();
    EXPECT_NEAR(m.ball().pos.x, x, 5e-5) << "time " << m.time();
  }
  m.take_events();
  m.step();
  EXPECT_EQ(m.time(), 7);
  EXPECT_EQ(m.mode(), PlayMode::AfterGoalLeft);
  EXPECT_NEAR(m.ball().pos.x, 53.8827, 5e-5);
  auto ev = m.take_events();
  ASSERT_FALSE(ev.empty());
  EXPECT_EQ(ev.front().message, "goal_l_1");
  std::printf("physics+referee: 5 ball positions and the goal at time 7 match rcssserver\n");
}

}  // namespace
}  // namespace unison::server
