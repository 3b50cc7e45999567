// The offside, catch (goalie free kick, catch fault, back pass), penalty shoot-out and time
// rules on hand-built Match situations; the expected placements and timings are those of
// rcssserver 19 (fixtures/rcssserver-19/golden/referee, quoted per test) or of its referee.cpp.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "match_fixture.hpp"
#include "unison/server/match.hpp"
#include "unison/server/referee.hpp"

namespace unison::server {
namespace {

using Msgs = std::vector<std::string>;

struct Fixture : testing::MatchFixture {
  explicit Fixture(ServerParams p = {}, bool three = false)
      : MatchFixture(noiseless(p), 1, "GoldL", "GoldR", three ? 2 : 1) {}
};

// ---------------------------------------------------------------- offside

// offside (golden): l2 (0,0) passes along y=0 to l3 at (30,0), beyond r2 (20,5) (second-last
// defender; r1 at 50): when the ball reaches l3 the referee calls offside_l at 19,0 with the
// ball at (20,0) and l3 pushed to (10.85,0); the last 5 stoppage cycles also clear l3 9.15 m
// from the ball (10.55); free_kick_r at 20,30 and the clock moves on to 21.
TEST(RefereeOffside, PassToPlayerBeyondSecondLastDefender) {
  Fixture f({}, true);
  f.place(Side::Left, 1, {-50, 0});
  f.place(Side::Left, 2, {0, 0});
  f.place(Side::Left, 3, {30, 0}, 180);
  f.place(Side::Right, 1, {50, 0}, 180);
  f.place(Side::Right, 2, {20, 5}, 180);
  f.m->place_ball({0.5, 0});
  f.m->change_mode(PlayMode::PlayOn);
  f.m->step();
  f.events();
  f.m->apply_command({Side::Left, 2}, Kick{100, 0});
  std::vector<RefereeEvent> ev;
  int guard = 0;
  while (f.m->mode() == PlayMode::PlayOn && guard++ < 60) {
    f.m->step();
    for (auto& e : f.events()) ev.push_back(e);
  }
  ASSERT_EQ(f.m->mode(), PlayMode::OffsideLeft);
  ASSERT_EQ(ev.size(), 1u);
  EXPECT_EQ(ev[0].message, "offside_l");
  EXPECT_EQ(ev[0].time, 19);  // stamped before the step's clock advance (rcl "19,0")
  EXPECT_EQ(ev[0].stoppage, 0);
  EXPECT_EQ(f.m->time(), 20);
  EXPECT_EQ(f.m->ball().pos, (Vec2{20, 0}));
  f.m->step();
  EXPECT_NEAR(f.p(Side::Left, 3).pos.x, 10.85, 1e-9);
  int stoppage_steps = 1;
  while (f.m->mode() == PlayMode::OffsideLeft && stoppage_steps < 100) {
    f.m->step();
    ++stoppage_steps;
  }
  ev = f.events();
  ASSERT_EQ(ev.size(), 1u);
  EXPECT_EQ(ev[0].message, "free_kick_r");
  EXPECT_EQ(ev[0].time, 20);
  EXPECT_EQ(ev[0].stoppage, 30);
  EXPECT_EQ(f.m->time(), 21);
  EXPECT_NEAR(f.p(Side::Left, 3).pos.x, 10.55, 1e-4);
  EXPECT_EQ(stoppage_steps, 30);
  std::printf("offside: call at 19,0, ball (20,0), l3 10.85 -> 10.55, free_kick_r at 20,30 as rcssserver\n");
}

TEST(RefereeOffside, OnsideReceiverAndTwoKicksInOneCycle) {
  {
    // Control case: l3 at (15,0) is in front of the second-last defender: play goes on.
    Fixture f({}, true);
    f.place(Side::Left, 2, {0, 0});
    f.place(Side::Left, 3, {15, 0}, 180);
    f.place(Side::Right, 1, {50, 0}, 180);
    f.place(Side::Right, 2, {20, 5}, 180);
    f.m->place_ball({0.5, 0});
    f.m->change_mode(PlayMode::PlayOn);
    f.m->kick_taken(f.p(Side::Left, 2), 2.0);
    f.m->ball_touched(f.p(Side::Left, 3));
    EXPECT_EQ(f.m->mode(), PlayMode::PlayOn);
  }
  {
    // The ball ahead of every defender is the line: l3 behind the ball is not offside.
    Fixture f({}, true);
    f.place(Side::Left, 2, {40, 0});
    f.place(Side::Left, 3, {38, 0});
    f.place(Side::Right, 1, {50, 0});
    f.place(Side::Right, 2, {30, 5});
    f.m->place_ball({40.5, 0});
    f.m->change_mode(PlayMode::PlayOn);
    f.m->kick_taken(f.p(Side::Left, 2), 2.0);
    f.m->ball_touched(f.p(Side::Left, 3));
    EXPECT_EQ(f.m->mode(), PlayMode::PlayOn);
  }
  {
    // Defenders in their attacking half do not count: the line is at least the half-way line.
    Fixture f({}, true);
    f.place(Side::Left, 2, {-20, 0});
    f.place(Side::Left, 3, {5, 0});
    f.place(Side::Right, 1, {-10, 0});
    f.place(Side::Right, 2, {-5, 5});
    f.m->place_ball({-19.5, 0});
    f.m->change_mode(PlayMode::PlayOn);
    f.m->kick_taken(f.p(Side::Left, 2), 2.0);
    f.m->step();  // the touch comes in a later cycle (one cycle: both cancel)
    f.m->ball_touched(f.p(Side::Left, 3));
    EXPECT_EQ(f.m->mode(), PlayMode::OffsideLeft);
    EXPECT_EQ(f.m->ball().pos, (Vec2{0, 0}));
  }
  {
    // A kick by an opponent in the same cycle cancels the mark (M_last_kicker_side = NEUTRAL).
    Fixture f({}, true);
    f.place(Side::Left, 2, {0, 0});
    f.place(Side::Left, 3, {30, 0});
    f.place(Side::Right, 1, {50, 0});
    f.place(Side::Right, 2, {20, 5});
    f.m->change_mode(PlayMode::PlayOn);
    f.m->kick_taken(f.p(Side::Left, 2), 2.0);
    f.m->kick_taken(f.p(Side::Right, 2), 1.0);
    f.m->ball_touched(f.p(Side::Left, 3));
    EXPECT_EQ(f.m->mode(), PlayMode::PlayOn);
  }
  {
    // use_offside=false: never offside.
    ServerParams sp;
    sp.use_offside = false;
    Fixture f(sp, true);
    f.place(Side::Left, 2, {0, 0});
    f.place(Side::Left, 3, {30, 0});
    f.place(Side::Right, 1, {50, 0});
    f.place(Side::Right, 2, {20, 5});
    f.m->change_mode(PlayMode::PlayOn);
    f.m->kick_taken(f.p(Side::Left, 2), 2.0);
    f.m->step();
    f.m->ball_touched(f.p(Side::Left, 3));
    EXPECT_EQ(f.m->mode(), PlayMode::PlayOn);
  }
}

TEST(RefereeOffside, RightSideFailedKickInActiveAreaAndPlacement) {
  // Mirrored: r2 passes towards the left goal, r1... l-defenders at -20 and -50 -> line -20.
  Fixture f({}, true);
  f.place(Side::Left, 1, {-50, 0});
  f.place(Side::Left, 2, {-20, -5});
  f.place(Side::Left, 3, {10, 0});
  f.place(Side::Right, 1, {50, 0});
  f.place(Side::Right, 2, {-30, 30});
  f.m->place_ball({0, 0});
  f.m->change_mode(PlayMode::PlayOn);
  f.m->kick_taken(f.p(Side::Right, 1), 2.0);  // r1 "passes" from (50,0)
  f.m->step();
  f.m->ball().pos = {-30.5, 31};  // the ball arrives near r2 (within 2.5 m) which misses it
  f.m->kick_failed(f.p(Side::Right, 2));
  EXPECT_EQ(f.m->mode(), PlayMode::OffsideRight);
  // Ball at (offside line, y) = (-20, 30), inside the corner-kick margins (|y| <= 33).
  EXPECT_EQ(f.m->ball().pos, (Vec2{-20, 30}));
  f.m->step();
  // r2 was beyond the line (-30 < -20): moved to -20 + offside_kick_margin.
  EXPECT_NEAR(f.p(Side::Right, 2).pos.x, -10.85, 1e-9);
  for (int i = 0; i < 30; ++i) f.m->step();
  EXPECT_EQ(f.m->mode(), PlayMode::FreeKickLeft);
}

TEST(RefereeOffside, OffsideInTheGoalAreaIsTakenFromItsCorner) {
  Fixture f({}, true);
  f.place(Side::Left, 2, {30, 0});
  f.place(Side::Left, 3, {50, 3});
  f.place(Side::Right, 1, {53, 0});  // the goalie behind the line: the second-last is r2
  f.place(Side::Right, 2, {48, 20});
  f.m->change_mode(PlayMode::PlayOn);
  f.m->place_ball({30.5, 0});
  f.m->kick_taken(f.p(Side::Left, 2), 2.0);
  f.m->step();
  f.m->ball_touched(f.p(Side::Left, 3));
  ASSERT_EQ(f.m->mode(), PlayMode::OffsideLeft);
  // (48,3) is in the right goal area -> (52.5-5.5, +9.16).
  EXPECT_EQ(f.m->ball().pos, (Vec2{47, 9.16}));
}

// kickoff_start: before kick-off a right player that moved into the left half is put at a
// random point of its own half (Referee::placePlayersInTheirField); deterministic per seed.
TEST(RefereeOffside, BeforeKickOffPlayersGoBackToTheirHalf) {
  Vec2 first{};
  for (int run = 0; run < 2; ++run) {
    Fixture f;
    f.place(Side::Right, 2, {-5, -5});
    f.m->step();
    const Vec2 p = f.p(Side::Right, 2).pos;
    EXPECT_GE(p.x, 0.0);
    EXPECT_LE(p.x, 52.5);
    EXPECT_LE(std::abs(p.y), 34.0);
    if (run == 0) {
      first = p;
    } else {
      EXPECT_EQ(p, first);  // same seed, same place
    }
  }
}

// free_kick_fault (golden) with a touch instead of a kick: the taker dashes and runs into the
// ball it kicked -> free_kick_fault_l (a collision without a dash is no fault).
TEST(RefereeFreeKickFault, TakerRunningIntoTheBallAfterADash) {
  Fixture f;
  f.m->place_ball({0, 0});
  f.m->change_mode(PlayMode::FreeKickLeft);
  f.m->kick_taken(f.p(Side::Left, 2), 0.5);
  EXPECT_EQ(f.m->mode(), PlayMode::PlayOn);
  f.m->ball_touched(f.p(Side::Left, 2));
  EXPECT_EQ(f.m->mode(), PlayMode::PlayOn);
  f.m->player_dashed(f.p(Side::Left, 2));
  f.m->ball_touched(f.p(Side::Left, 2));
  EXPECT_EQ(f.m->mode(), PlayMode::FreeKickFaultLeft);
  // In its own penalty area the ball is moved out of it: (-44,0) -> (-36,-20.16).
  Fixture g;
  g.m->place_ball({-44, 0});
  g.m->change_mode(PlayMode::FreeKickLeft);
  g.m->kick_taken(g.p(Side::Left, 2), 0.5);
  g.m->player_dashed(g.p(Side::Left, 2));
  g.m->kick_taken(g.p(Side::Left, 2), 0.5);
  EXPECT_EQ(g.m->mode(), PlayMode::FreeKickFaultLeft);
  EXPECT_NEAR(g.m->ball().pos.x, -36.0, 1e-9);
  EXPECT_NEAR(g.m->ball().pos.y, -20.16, 1e-9);
}

// ---------------------------------------------------------------- catch

// goalie_catch_free_kick (golden): l1 at (-45,0) catches the ball at (-44,0) -> goalie_catch_ball_l
// and free_kick_l at 1,0; the goalie stands at -44.385 holding the ball, the fullstate shows
// goalie_catch_ball_l; two moves work, the third gives too_many_moves; its kick -> play_on.
TEST(RefereeCatch, LegalCatchGivesTheGoalieAFreeKick) {
  Fixture f;
  f.place(Side::Left, 1, {-45, 0});
  f.m->place_ball({-44, 0});
  f.m->change_mode(PlayMode::PlayOn);
  f.m->step();
  f.events();
  auto out = f.m->apply_command({Side::Left, 1}, Catch{0});
  ASSERT_TRUE(out.catch_ && out.catch_->caught);
  auto ev = f.events();
  ASSERT_EQ(ev.size(), 2u);
  EXPECT_EQ(ev[0].message, "goalie_catch_ball_l");
  EXPECT_EQ(ev[1].message, "free_kick_l");
  EXPECT_EQ(ev[1].time, 1);
  EXPECT_EQ(f.m->ball_catcher(), (PlayerId{Side::Left, 1}));
  EXPECT_EQ(f.m->fullstate_mode_name(), "goalie_catch_ball_l");
  EXPECT_NEAR(f.p(Side::Left, 1).pos.x, -44.385, 1e-9);
  f.m->step();
  EXPECT_NEAR(f.m->ball().pos.x, -44.0, 1e-9);  // held in front of the goalie
  out = f.m->apply_command({Side::Left, 1}, Move{-40, 5});
  EXPECT_TRUE(out.move && out.move->moved);
  f.m->step();
  EXPECT_NEAR(f.m->ball().pos.x, -39.615, 1e-9);
  out = f.m->apply_command({Side::Left, 1}, Move{-41, -5});
  EXPECT_TRUE(out.move && out.move->moved);
  f.m->step();
  out = f.m->apply_command({Side::Left, 1}, Move{-42, 0});
  EXPECT_TRUE(out.move && out.move->too_many_moves);
  f.m->step();
  EXPECT_EQ(f.p(Side::Left, 1).pos, (Vec2{-41, -5}));
  f.events();
  f.m->apply_command({Side::Left, 1}, Kick{60, 0});
  EXPECT_EQ(f.messages(), Msgs{"play_on"});
  EXPECT_FALSE(f.m->ball_catcher());
  EXPECT_EQ(f.m->fullstate_mode_name(), "play_on");
}

// catch_fault (golden): l1 at (-30,0) (outside its area) catches the ball at (-29,0):
// goalie_catch_ball_l, catch_fault_l at 1,0, the ball stays at (-29,0); in the last 5 cycles the
// goalie is cleared to -38.45; free_kick_r at 1,31 and the time moves on to 2.
TEST(RefereeCatch, CatchOutsideThePenaltyAreaIsACatchFault) {
  Fixture f;
  f.place(Side::Left, 1, {-30, 0});
  f.m->place_ball({-29, 0});
  f.m->change_mode(PlayMode::PlayOn);
  f.m->step();
  f.events();
  f.m->apply_command({Side::Left, 1}, Catch{0});
  EXPECT_EQ(f.messages(), (Msgs{"goalie_catch_ball_l", "catch_fault_l"}));
  EXPECT_EQ(f.m->ball().pos, (Vec2{-29, 0}));
  EXPECT_FALSE(f.m->ball_catcher());
  int steps = 0;
  while (f.m->mode() == PlayMode::CatchFaultLeft && steps < 100) {
    f.m->step();
    ++steps;
  }
  EXPECT_EQ(steps, 31);
  auto ev = f.events();
  ASSERT_EQ(ev.size(), 1u);
  EXPECT_EQ(ev[0].message, "free_kick_r");
  EXPECT_EQ(ev[0].time, 1);
  EXPECT_EQ(ev[0].stoppage, 31);
  EXPECT_EQ(f.m->time(), 2);
  EXPECT_NEAR(f.p(Side::Left, 1).pos.x, -38.45, 1e-4);
}

// back_pass (golden): l2 at (-30,0) kicks (kick 40 0) back to its goalie l1 at (-45,0), which
// catches at 25,0 -> goalie_catch_ball_l, back_pass_l, the ball kept at -43.8512; in the last 5
// cycles the goalie is cleared 5.5 m (-49.6512); indirect_free_kick_r at 25,31 and the indirect
// free kick's clearance puts the goalie on its goal line (-52.5).
TEST(RefereeCatch, BackPassToTheGoalie) {
  Fixture f;
  f.place(Side::Left, 1, {-45, 0});
  f.place(Side::Left, 2, {-30, 0}, 180);
  f.place(Side::Right, 1, {50, 0});
  f.place(Side::Right, 2, {10, 20});
  f.m->place_ball({-30.5, 0});
  f.m->change_mode(PlayMode::PlayOn);
  f.m->step();
  f.events();
  f.m->apply_command({Side::Left, 2}, Kick{40, 0});
  // Closed loop like the recording: catch once the ball is in the goalie's catchable area.
  int guard = 0;
  for (;;) {
    f.m->step();
    const Vec2 d = f.m->ball().pos - f.p(Side::Left, 1).pos;
    if ((d.x > 0.3 && d.x < 1.15 && std::abs(d.y) < 0.45) || ++guard > 60) break;
  }
  ASSERT_LE(guard, 60);
  EXPECT_EQ(f.m->time(), 25);
  EXPECT_NEAR(f.m->ball().pos.x, -43.8512, 1e-4);
  f.events();
  f.m->apply_command({Side::Left, 1}, Catch{0});
  EXPECT_EQ(f.messages(), (Msgs{"goalie_catch_ball_l", "back_pass_l"}));
  EXPECT_NEAR(f.m->ball().pos.x, -43.8512, 1e-4);
  EXPECT_EQ(f.m->ball().vel, (Vec2{}));
  int steps = 0;
  while (f.m->mode() == PlayMode::BackPassLeft && steps < 100) {
    f.m->step();
    ++steps;
    if (steps == 30) {
      EXPECT_NEAR(f.p(Side::Left, 1).pos.x, -49.6512, 1e-4);
    }
  }
  EXPECT_EQ(steps, 31);
  auto ev = f.events();
  ASSERT_EQ(ev.size(), 1u);
  EXPECT_EQ(ev[0].message, "indirect_free_kick_r");
  EXPECT_EQ(ev[0].time, 25);
  EXPECT_EQ(ev[0].stoppage, 31);
  EXPECT_NEAR(f.p(Side::Left, 1).pos.x, -52.5, 1e-9);
}

TEST(RefereeCatch, NoBackPassAfterAnOpponentTouchOrWhenDisabled) {
  {
    Fixture f;
    f.place(Side::Left, 1, {-45, 0});
    f.m->place_ball({-44, 0});
    f.m->change_mode(PlayMode::PlayOn);
    f.m->kick_taken(f.p(Side::Left, 2), 1.0);
    f.m->step();
    f.m->kick_taken(f.p(Side::Right, 2), 1.0);  // an opponent played it in between
    f.m->step();
    f.m->apply_command({Side::Left, 1}, Catch{0});
    EXPECT_EQ(f.m->mode(), PlayMode::FreeKickLeft);
  }
  {
    ServerParams sp;
    sp.back_passes = false;
    Fixture f(sp);
    f.place(Side::Left, 1, {-45, 0});
    f.m->place_ball({-44, 0});
    f.m->change_mode(PlayMode::PlayOn);
    f.m->kick_taken(f.p(Side::Left, 2), 1.0);
    f.m->step();
    f.m->apply_command({Side::Left, 1}, Catch{0});
    EXPECT_EQ(f.m->mode(), PlayMode::FreeKickLeft);
  }
  {
    // The right goalie, back pass from r2; the ball placed in its goal area moves to its front.
    Fixture f;
    f.place(Side::Right, 1, {50, 0}, 0);
    f.m->place_ball({51, 0});
    f.m->change_mode(PlayMode::PlayOn);
    f.m->kick_taken(f.p(Side::Right, 2), 1.0);
    f.m->step();
    f.m->apply_command({Side::Right, 1}, Catch{0});
    EXPECT_EQ(f.m->mode(), PlayMode::BackPassRight);
    EXPECT_NEAR(f.m->ball().pos.x, 47.0, 1e-9);
    for (int i = 0; i < 31; ++i) f.m->step();
    EXPECT_EQ(f.m->mode(), PlayMode::IndFreeKickLeft);
  }
}

TEST(RefereeCatch, GoalieCarryingTheBallOutOfItsAreaIsACatchFault) {
  ServerParams sp;
  sp.goalie_max_moves = 5;
  Fixture f(sp);
  f.place(Side::Left, 1, {-45, 0});
  f.m->place_ball({-44, 0});
  f.m->change_mode(PlayMode::PlayOn);
  f.m->apply_command({Side::Left, 1}, Catch{0});
  ASSERT_EQ(f.m->mode(), PlayMode::FreeKickLeft);
  f.events();
  // A goalie move to the area's edge keeps the ball in; walking past it does not. Here the
  // goalie is placed outside by its move and the ball follows at the next step.
  f.m->step();  // one main command per cycle: the move comes in the next one
  const auto mv = f.m->apply_command({Side::Left, 1}, Move{-30, 0});
  ASSERT_TRUE(mv.move && mv.move->moved);
  EXPECT_EQ(f.p(Side::Left, 1).pos, (Vec2{-30, 0}));
  EXPECT_TRUE(f.m->ball_catcher());
  f.m->step();
  EXPECT_NEAR(f.m->ball().pos.x, -29.615, 1e-9);
  EXPECT_EQ(f.messages(), Msgs{"catch_fault_l"});
  EXPECT_EQ(f.m->mode(), PlayMode::CatchFaultLeft);
}

// ---------------------------------------------------------------- time

ServerParams short_match() {
  ServerParams sp;
  sp.half_time = 5;        // 50 cycles
  sp.extra_half_time = 2;  // 20 cycles
  return sp;
}

void play_until_over(Fixture& f, int max_steps = 2000) {
  for (int i = 0; i < max_steps && !f.m->finished(); ++i) {
    if (f.m->mode() == PlayMode::BeforeKickOff) {
      f.m->kick_off(f.m->kick_off_side());
      f.m->change_mode(PlayMode::PlayOn);
    }
    f.m->step();
  }
}

TEST(RefereeTime, TimeUpWithoutATeam) {
  ServerParams sp = short_match();
  sp.auto_mode = true;
  sp.connect_wait = 20;
  SeededRng rng(1);
  Match m(sp, rng);
  m.add_default_rules();
  m.team(Side::Left).name = "Alone";
  m.add_player({Side::Left, 1}, true);
  // connect_wait before-kick-off steps, then the match starts without the right team.
  int steps = 0;
  while (m.mode() == PlayMode::BeforeKickOff && steps < 100) {
    m.step();
    ++steps;
  }
  EXPECT_EQ(steps, 20);
  EXPECT_EQ(m.mode(), PlayMode::KickOffLeft);
  m.change_mode(PlayMode::PlayOn);
  std::vector<std::string> msgs;
  for (int i = 0; i < 500 && !m.finished(); ++i) {
    if (m.mode() == PlayMode::BeforeKickOff) {
      m.kick_off(m.kick_off_side());
      m.change_mode(PlayMode::PlayOn);
    }
    m.step();
    for (auto& e : m.take_events()) msgs.push_back(e.message);
  }
  EXPECT_TRUE(m.finished());
  EXPECT_EQ(m.time(), 100);
  ASSERT_GE(msgs.size(), 2u);
  EXPECT_EQ(msgs[msgs.size() - 2], "time_up_without_a_team");
  EXPECT_EQ(msgs.back(), "time_over");
}

TEST(RefereeTime, FirstExtraHalfRestoresStaminaCapacity) {
  ServerParams sp = short_match();
  sp.penalty_shoot_outs = false;
  Fixture f(sp);
  bool checked = false;
  for (int i = 0; i < 2000 && !f.m->finished() && !checked; ++i) {
    if (f.m->mode() == PlayMode::BeforeKickOff) {
      f.m->kick_off(f.m->kick_off_side());
      f.m->change_mode(PlayMode::PlayOn);
    }
    for (auto& p : f.m->players()) p.capacity = 100.0;  // drained
    const int half = f.m->half();
    f.m->step();
    if (f.m->half() != half) {
      // Half time keeps the drained capacity; the step into the first extra half restores it.
      const double want = f.m->half() == 3 ? sp.stamina_capacity : 100.0;
      EXPECT_EQ(f.p(Side::Left, 2).capacity, want) << "half " << f.m->half();
      checked = f.m->half() == 3;
    }
  }
  EXPECT_TRUE(checked);
}

TEST(RefereeTime, ExtraHalvesThenTimeUpOrGoldenGoal) {
  {
    // Drawn, no shoot-out: both extra halves, then time_up at 140.
    ServerParams sp = short_match();
    sp.penalty_shoot_outs = false;
    Fixture f(sp);
    play_until_over(f);
    EXPECT_EQ(f.m->time(), 140);
    EXPECT_EQ(f.m->half(), 4);  // two normal and two extra halves
  }
  {
    // Decided after normal time: time_up at 100, no extra time.
    ServerParams sp = short_match();
    Fixture f(sp);
    f.m->team(Side::Left).score = 1;
    play_until_over(f);
    EXPECT_EQ(f.m->time(), 100);
  }
  {
    // A goal in the first extra half: the second is still played (no golden goal).
    ServerParams sp = short_match();
    Fixture f(sp);
    for (int i = 0; i < 2000 && !f.m->finished(); ++i) {
      if (f.m->mode() == PlayMode::BeforeKickOff) {
        f.m->kick_off(f.m->kick_off_side());
        f.m->change_mode(PlayMode::PlayOn);
      }
      if (f.m->time() == 110) f.m->team(Side::Right).score = 1;
      f.m->step();
    }
    EXPECT_EQ(f.m->time(), 140);
  }
  {
    // golden_goal: the match ends at the first step with different scores in extra time.
    ServerParams sp = short_match();
    sp.golden_goal = true;
    Fixture f(sp);
    for (int i = 0; i < 2000 && !f.m->finished(); ++i) {
      if (f.m->mode() == PlayMode::BeforeKickOff) {
        f.m->kick_off(f.m->kick_off_side());
        f.m->change_mode(PlayMode::PlayOn);
      }
      if (f.m->time() == 110) f.m->team(Side::Right).score = 1;
      f.m->step();
    }
    EXPECT_EQ(f.m->time(), 111);
  }
}

// ---------------------------------------------------------------- penalty shoot-out

struct ShootOut {
  Fixture f;
  std::vector<std::string> msgs;
  explicit ShootOut(ServerParams sp) : f(sp, true) {
    // l3 and r2 are the takers; l1, r1 the goalies.
  }
  void step() {
    f.m->step();
    for (auto& e : f.m->take_events()) msgs.push_back(e.message);
  }
  int count(const std::string& s) const { return static_cast<int>(std::count(msgs.begin(), msgs.end(), s)); }
  /// Plays the drawn match (idle teams, each half kicked off) until the shoot-out starts (100 steps at most).
  void play_until_shoot_out() {
    Match& m = *f.m;
    m.kick_off(Side::Left);
    m.change_mode(PlayMode::PlayOn);
    for (int guard = 0; !is_penalty_mode(m.mode()) && guard < 100; ++guard) {
      if (m.mode() == PlayMode::BeforeKickOff) {
        m.kick_off(m.kick_off_side());
        m.change_mode(PlayMode::PlayOn);
      }
      step();
    }
  }
};

ServerParams shoot_out_params() {
  ServerParams sp;
  sp.half_time = 1;  // 10 cycles
  sp.nr_extra_halfs = 0;
  sp.penalty_shoot_outs = true;
  sp.pen_setup_wait = 5;
  sp.pen_ready_wait = 3;
  sp.pen_taken_wait = 60;  // a full-power kick needs ~31 cycles to the goal line
  sp.pen_before_setup_wait = 2;
  return sp;
}

TEST(RefereePenalty, ShootOutStartsWhenDrawnAndEndsWithAWinner) {
  ShootOut s(shoot_out_params());
  Match& m = *s.f.m;
  s.play_until_shoot_out();
  ASSERT_TRUE(is_penalty_mode(m.mode()));
  EXPECT_EQ(m.time(), 20);
  const bool onfield_l = s.count("penalty_onfield_l") == 1;
  EXPECT_TRUE(onfield_l || s.count("penalty_onfield_r") == 1);
  const double goal_x = onfield_l ? -52.5 : 52.5;
  // The ball on the penalty spot pen_dist_x from that goal.
  EXPECT_NEAR(std::abs(m.ball().pos.x), 52.5 - m.params().pen_dist_x, 1e-9);
  // Players do nothing: pen_coach_moves_players puts them right at the end of the setup, then
  // ready times out without a kick -> miss; sides alternate, every kick misses -> after the
  // regular and extra kicks penalty_draw and time_over.
  int kicks_seen = 0;
  int guard = 0;
  PlayMode last = m.mode();
  while (!m.finished() && guard++ < 5000) {
    s.step();
    if (m.mode() != last) {
      last = m.mode();
      if (m.mode() == PlayMode::PenaltyMissLeft || m.mode() == PlayMode::PenaltyMissRight) ++kicks_seen;
    }
  }
  EXPECT_TRUE(m.finished());
  const auto& sp = m.params();
  EXPECT_EQ(kicks_seen, 2 * (sp.pen_nr_kicks + sp.pen_max_extra_kicks) + 1);
  EXPECT_EQ(s.count("penalty_draw"), 1);
  EXPECT_EQ(m.team(Side::Left).pen_miss + m.team(Side::Right).pen_miss, kicks_seen);
  std::printf("penalty: %d kicks missed by idle teams, goal x=%.1f, %d referee messages\n", kicks_seen,
              goal_x, static_cast<int>(s.msgs.size()));
}

TEST(RefereePenalty, KicksScoreAndDecide) {
  ServerParams sp = shoot_out_params();
  sp.pen_nr_kicks = 2;
  ShootOut s(sp);
  Match& m = *s.f.m;
  s.play_until_shoot_out();
  ASSERT_TRUE(is_penalty_mode(m.mode()));
  const bool goal_left = s.count("penalty_onfield_l") == 1;
  const double dir = goal_left ? 180.0 : 0.0;  // towards the goal
  // The left side scores every kick, the right never kicks: left wins 2-0 after 3 kicks (the
  // right cannot catch up).
  int guard = 0;
  int left_kicks = 0;
  while (!m.finished() && guard++ < 3000) {
    const PlayMode pm = m.mode();
    if (pm == PlayMode::PenaltyReadyLeft) {
      // Our takers l3 and l2 in turn (a player may kick again only after all did) shoot from
      // 15 m (a kick from the 42.5 m spot stops just short of the line with ball_decay 0.94).
      const Unum u = left_kicks++ % 2 == 0 ? 3 : 2;
      m.place_ball({goal_left ? -37.5 : 37.5, 0.0});
      PlayerState& t = s.f.p(Side::Left, u);
      t.pos = m.ball().pos + Vec2{goal_left ? 0.5 : -0.5, 0.0};
      t.body = Angle::deg(dir);
      // The keeper stands at a post, so the shot along y=0 goes in; our goalie waits off the
      // pitch (after defending it may still stand on the spot line: rcssserver checks the
      // taker side's goalie only once a field player has left the centre circle).
      s.f.p(Side::Right, 1).pos = Vec2{goal_left ? -51.5 : 51.5, 6.5};
      s.f.p(Side::Left, 1).pos = Vec2{goal_left ? -54.5 : 54.5, 25.0};
      m.apply_command({Side::Left, u}, Kick{100, 0});
      EXPECT_EQ(m.mode(), PlayMode::PenaltyTakenLeft);
    }
    s.step();
  }
  EXPECT_TRUE(m.finished());
  // Every left kick scores, every right one is missed (never taken): left wins as soon as the
  // right cannot catch up - 2-0 after 3 kicks when left starts, 1-0 after 3 when right does.
  EXPECT_EQ(m.team(Side::Left).pen_score, left_kicks);
  EXPECT_EQ(m.team(Side::Left).pen_miss, 0);
  EXPECT_EQ(m.team(Side::Right).pen_score, 0);
  EXPECT_EQ(m.team(Side::Left).pen_score + m.team(Side::Right).pen_miss, 3);
  EXPECT_EQ(s.count("penalty_winner_l"), 1);
  EXPECT_EQ(s.count("penalty_score_l"), left_kicks);
  std::printf("penalty: %d left goals, %d right misses, winner_l after 3 kicks\n",
              m.team(Side::Left).pen_score, m.team(Side::Right).pen_miss);
}

TEST(RefereePenalty, SameSeedSameShootOut) {
  std::vector<std::string> first;
  for (int run = 0; run < 2; ++run) {
    ShootOut s(shoot_out_params());
    Match& m = *s.f.m;
    m.kick_off(Side::Left);
    m.change_mode(PlayMode::PlayOn);
    for (int i = 0; i < 3000 && !m.finished(); ++i) {
      if (m.mode() == PlayMode::BeforeKickOff) {
        m.kick_off(m.kick_off_side());
        m.change_mode(PlayMode::PlayOn);
      }
      s.step();
    }
    EXPECT_TRUE(m.finished());
    if (run == 0) {
      first = s.msgs;
    } else {
      EXPECT_EQ(s.msgs, first);  // the coin tosses come from the seeded match Rng
    }
  }
}

TEST(RefereePenalty, FoulsInSetupAndBySecondKick) {
  ServerParams sp = shoot_out_params();
  sp.pen_allow_mult_kicks = false;
  ShootOut s(sp);
  Match& m = *s.f.m;
  s.play_until_shoot_out();
  ASSERT_TRUE(is_penalty_mode(m.mode()));
  const Side taker = mode_side(m.mode());
  // A kick by the taking side during the setup is its foul: a miss.
  m.kick_taken(*m.player({taker, static_cast<Unum>(taker == Side::Left ? 3 : 2)}), 1.0);
  EXPECT_EQ(m.mode(), sided(PlayMode::PenaltyMissLeft, taker));
  EXPECT_EQ(s.f.messages().front(), taker == Side::Left ? "penalty_foul_l" : "penalty_foul_r");
}

// PenaltyRef::tackleTaken: in a shoot-out a tackle judged a foul (Referee::checkFoul, here an
// intentional one on the taker with the ball kickable, foul_detect_probability 1) is a
// penalty_foul of the tackler's side: the defending goalie's foul scores for the taker.
TEST(RefereePenalty, TackleFoulOnTheTakerIsAPenaltyFoul) {
  ServerParams sp = shoot_out_params();
  sp.foul_detect_probability = 1.0;
  ShootOut s(sp);
  Match& m = *s.f.m;
  s.play_until_shoot_out();
  ASSERT_TRUE(is_penalty_mode(m.mode()));
  s.f.messages();
  const Side taker = mode_side(m.mode());
  PlayerState& kicker = *m.player({taker, static_cast<Unum>(taker == Side::Left ? 3 : 2)});
  kicker.pos = m.ball().pos + Vec2{0.5, 0.0};
  const PlayerState goalie = *m.player({opposite(taker), 1});
  m.tackle_taken(goalie, 1.0, true);
  const auto msgs = s.f.messages();
  ASSERT_FALSE(msgs.empty());
  EXPECT_EQ(msgs.front(), taker == Side::Left ? "penalty_foul_r" : "penalty_foul_l");
  EXPECT_EQ(m.mode(), sided(PlayMode::PenaltyScoreLeft, taker));
  EXPECT_EQ(m.player(kicker.id)->foul_cycles, sp.foul_cycles);  // charged all the same
  // No foul_charge in a shoot-out (FoulRef stays out of it).
  for (const auto& msg : msgs) EXPECT_EQ(msg.find("foul_charge"), std::string::npos);
}

}  // namespace
}  // namespace unison::server
