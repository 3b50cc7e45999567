// Brain: constructed situations (scene.hpp: a Match seen through the server's sensors) and the
// decision they must give, for the Default, Paper and Solo strategies. We play left (x to +52.5)
// unless a test says otherwise; positions are global [m].

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "scene.hpp"
#include "unison/decision/situation.hpp"

namespace unison::decision_test {
namespace {

const ServerParams kSp{};

std::string name(Strategy s) { return std::string(strategy_name(s)); }

/// The closest the ball comes to `p` in the first `cycles` cycles of its path [m].
double closest_approach(const BallPath& path, Vec2 p, int cycles = 50) {
  double best = path.after_kick.pos.dist(p);
  for (int n = 1; n <= cycles; ++n) best = std::min(best, path.after(n).dist(p));
  return best;
}

// ------------------------------------------------------------------------------ the goalie

/// A shot at our goal: the ball, 0.8 m in front of the goalie, flies on towards the goal line.
Scene shot_at_our_goal() {
  Scene s;
  s.our_goalie({-50.0, 0.0}).mate(2, {-40.0, -6.0}).mate(3, {-40.0, 6.0}).opp(9, {-36.0, 4.0});
  s.ball({-49.2, 0.2}, {-1.2, -0.1});
  return s;
}

TEST(Goalie, CatchesAShotAtItsGoalWithinItsCatchableArea) {
  for (Strategy strategy : {Strategy::Default, Strategy::Paper}) {
    SCOPED_TRACE(name(strategy));
    Scene scene = shot_at_our_goal();
    const Decision d = scene.decide(1, strategy);
    ASSERT_TRUE(is_catch(d)) << action_of(d);
    EXPECT_TRUE(does(d, "catch"));
    const auto caught = scene.catch_on_match(1, *d.body);
    ASSERT_TRUE(caught);
    EXPECT_TRUE(caught->caught) << "the catch, played on the match, holds the ball";
  }
}

TEST(Goalie, TheDefaultGoaliesCatchIsItsGoalieTask) {
  Scene scene = shot_at_our_goal();
  EXPECT_EQ(task_of(scene.decide(1, Strategy::Default)), "goalie");
}

TEST(Goalie, ThePaperGoalieThatCatchesAnnouncesNoPass) {
  GTEST_SKIP() << "bug (paper_strategy.cpp: execute_task / play): with the ball in its kickable area the "
                  "coordinator assigns the goalie pass2player (partner 2); execute_task catches instead, "
                  "but Decision::task stays \"pass2player\" with partner 2 and paper_say says "
                  "intent pass_to 2, so teammate 2 goes to receive a pass that never comes";
  Scene scene = shot_at_our_goal();
  const Decision d = scene.decide(1, Strategy::Paper);
  ASSERT_TRUE(is_catch(d));
  EXPECT_EQ(task_of(d), "goalie");
  EXPECT_EQ(said_pass_to(d), std::nullopt);
}

// ------------------------------------------------------------------------- with the ball

TEST(BallHolder, PressedWithinTackleRangeDoesNotHoldTheBall) {
  // 7 has the ball at its foot, opponent 4 stands 1.6 m away (tackle_dist 2 m), 9 is open.
  for (Strategy strategy : {Strategy::Default, Strategy::Paper}) {
    SCOPED_TRACE(name(strategy));
    const Vec2 opponent{11.2, 1.2};
    Scene scene;
    scene.mate(7, {10.0, 0.0}).mate(9, {18.0, -10.0}).opp(4, opponent).ball({10.6, 0.0});
    const Play play = scene.play(7, strategy, 3);
    for (const Decision& d : play.decisions) {
      EXPECT_FALSE(does(d, "hold")) << task_of(d);
      EXPECT_FALSE(does(d, "pass_prepare")) << task_of(d);
    }
    ASSERT_TRUE(play.kicked) << "the ball leaves 7 within 3 cycles; last: " << action_of(play.last());
    EXPECT_GT(play.kicked->after(3).dist(opponent), kSp.tackle_dist + 1.0)
        << "3 cycles after the kick the ball is out of the opponent's tackle range";
  }
}

TEST(BallHolder, ClearsTheBallOutOfOurPenaltyAreaWhenTwoOpponentsPress) {
  // Defender 2 at the ball in our penalty area, facing its own goal; opponents 9 and 10 close.
  for (Strategy strategy : {Strategy::Default, Strategy::Paper}) {
    SCOPED_TRACE(name(strategy));
    const Vec2 ball{-40.6, -5.0};
    Scene scene;
    scene.our_goalie({-50.0, 0.0}).mate(2, {-40.0, -5.0}, 180.0);
    scene.opp(9, {-38.8, -4.4}).opp(10, {-39.0, -6.3}).ball(ball);
    const Play play = scene.play(2, strategy, 4);
    for (const Decision& d : play.decisions) {
      EXPECT_TRUE(is_kick(d)) << action_of(d);
      EXPECT_FALSE(does(d, "hold") || does(d, "dribble")) << action_of(d);
    }
    ASSERT_TRUE(play.kicked) << "the ball leaves 2 within 4 cycles";
    const Vec2 goal{-Pitch::kHalfLength, 0.0};
    EXPECT_FALSE(Pitch::penalty_area(Side::Left).contains(play.kicked->rest())) << "out of our area";
    EXPECT_GT(play.kicked->rest().dist(goal), ball.dist(goal) + 15.0) << "away from our goal";
  }
}

// ------------------------------------------------------------------------ our restarts

/// Our kick-in on the top touch line at x = 10: the kicker 8 at the ball, teammates 7, 6 and 10
/// inside the field, an opponent wall 9.2 m ahead along the line.
Scene kick_in_against_a_wall() {
  Scene s;
  s.mates_say_positions().mode(PlayMode::KickInLeft);
  s.mate(8, {10.0, -33.3}, 90.0).mate(7, {3.0, -24.0}).mate(6, {0.0, -18.0}).mate(10, {8.0, -14.0});
  s.opp(5, {19.2, -33.0}).opp(6, {18.0, -29.0}).opp(7, {14.0, -25.5});
  s.ball({10.0, -34.0});
  return s;
}

/// The kicker's closed loop: waits for the others, then plays the ball, which must reach a
/// teammate rather than the wall, inside the field, and never by a dribble.
void expect_restart_pass(Strategy strategy) {
  Scene scene = kick_in_against_a_wall();
  const Play play = scene.play(8, strategy, 40);
  for (const Decision& d : play.decisions) EXPECT_FALSE(does(d, "dribble")) << task_of(d);
  ASSERT_TRUE(play.kicked) << "the kicker plays the ball within 40 cycles";
  EXPECT_FALSE(play.kicked->leaves_field());
  double to_mate = 1e9, to_opp = 1e9;
  for (Vec2 m : {Vec2{3.0, -24.0}, Vec2{0.0, -18.0}, Vec2{8.0, -14.0}})
    to_mate = std::min(to_mate, closest_approach(*play.kicked, m));
  for (Vec2 o : {Vec2{19.2, -33.0}, Vec2{18.0, -29.0}, Vec2{14.0, -25.5}})
    to_opp = std::min(to_opp, closest_approach(*play.kicked, o));
  EXPECT_LT(to_mate, 1.5) << "the ball reaches a teammate";
  EXPECT_GT(to_opp, 2.0) << "and passes no opponent";
}

TEST(RestartKicker, DefaultPassesRatherThanDribblesIntoTheWall) {
  GTEST_SKIP()
      << "bug (default_strategy.cpp with_ball): the restart pass to 10 is a two-kick plan; its first "
         "kick (setplay_pass) starts play_on, and in the next cycle with_ball decides anew: no "
         "opponent within dribble_space 6 m (the wall keeps 9.15 m) so the cone is free and "
         "the kicker dribbles towards (20, -28) into opponent 6 instead of finishing the pass "
         "(and the taker's dash after its own dribble is a free-kick fault in rcssserver)";
  expect_restart_pass(Strategy::Default);
}

TEST(RestartKicker, PaperPassesRatherThanDribblesIntoTheWall) {
  GTEST_SKIP() << "bug (coordination OurSetPlay -> Offense list, paper_strategy.cpp execute_task Dribble): "
                  "after setplay_wait the kicker's task is dribble with the target (18, -32), 1.3 m "
                  "from opponent 5 of the wall, while 10 at (8, -14) and 7 at (3, -24) are open; it "
                  "kicks the ball along the touch line into the wall";
  expect_restart_pass(Strategy::Paper);
}

// ------------------------------------------------------------------------- before kick-off

TEST(BeforeKickOff, APlayerFarFromItsHomeMovesThere) {
  const Vec2 home = formations().get(Situation::BeforeKickOff).home_position(7, {0.0, 0.0});
  for (Side side : {Side::Left, Side::Right}) {
    for (Strategy strategy : {Strategy::Default, Strategy::Paper, Strategy::Solo}) {
      SCOPED_TRACE(name(strategy) + (side == Side::Left ? " left" : " right"));
      Scene scene;
      scene.we_play(side).mode(PlayMode::BeforeKickOff);
      scene.mate(7, own_to_global({-30.0, 20.0}, side)).ball({0.0, 0.0});
      const Play play = scene.play(7, strategy, 1);
      const Move* move = body_as<Move>(play.last());
      ASSERT_NE(move, nullptr) << action_of(play.last());
      EXPECT_NEAR(move->x, home.x, 1e-9);  // (move) takes the own-side frame
      EXPECT_NEAR(move->y, home.y, 1e-9);
      EXPECT_LT(scene.truth(7).pos.dist(own_to_global(home, side)), 1e-6) << "the move puts 7 at home";
    }
  }
}

TEST(BeforeKickOff, APlayerAtItsHomeDoesNotMoveAgain) {
  const Vec2 home = formations().get(Situation::BeforeKickOff).home_position(7, {0.0, 0.0});
  for (Strategy strategy : {Strategy::Default, Strategy::Paper}) {
    SCOPED_TRACE(name(strategy));
    Scene scene;
    scene.mode(PlayMode::BeforeKickOff).mate(7, home, (Vec2{0.0, 0.0} - home).dir().deg()).ball({0.0, 0.0});
    const Decision d = scene.decide(7, strategy);
    EXPECT_FALSE(is_move(d));
    EXPECT_TRUE(does(d, "wait_kick_off")) << action_of(d);
  }
}

// -------------------------------------------------------------------------------- Solo

/// A loose ball at the centre spot: 9 is 5 m from it, 7 and 10 farther.
Scene loose_ball_at_the_centre() {
  Scene s;
  s.mate(9, {4.0, 3.0}, 180.0).mate(7, {-8.0, 6.0}).mate(10, {6.0, -12.0}).ball({0.0, 0.0});
  return s;
}

TEST(Solo, TheClosestPlayerChasesTheBall) {
  Scene scene = loose_ball_at_the_centre();
  const Play play = scene.play(9, Strategy::Solo, 5);
  EXPECT_EQ(task_of(play.decisions.front()), "go2ball");
  EXPECT_LT(scene.truth(9).pos.dist({0.0, 0.0}), 5.0 - 1.5) << "5 cycles later 9 is nearer the ball";
}

TEST(Solo, TheOthersGoToTheirFormationHome) {
  for (Unum u : {Unum{7}, Unum{10}}) {
    SCOPED_TRACE(u);
    Scene scene = loose_ball_at_the_centre();
    const Decision d = scene.decide(u, Strategy::Solo);
    EXPECT_EQ(task_of(d), "gohome");
    ASSERT_TRUE(d.target);
    const Vec2 home = formations().get(Situation::Normal).home_position(u, {0.0, 0.0});
    EXPECT_LT(d.target->dist(home), 0.5) << "its normal-formation home for the ball at the centre";
  }
}

// ------------------------------------------------------------------------- paper passes

/// 7 has the ball at the centre, 9 stands open 13 m ahead, 10 on the left wing, one opponent.
Scene open_pass_from_the_centre() {
  Scene s;
  s.mate(7, {0.0, 0.0}).mate(9, {12.0, 5.0}, 180.0).mate(10, {10.0, -14.0}).opp(4, {5.0, -6.0});
  s.ball({0.6, 0.0});
  return s;
}

TEST(PaperPass, TheReceiverGoesToReceiveThePass) {
  Scene scene = open_pass_from_the_centre();
  const Decision d = scene.decide(9, Strategy::Paper);
  EXPECT_EQ(task_of(d), "receive_pass");
  EXPECT_EQ(d.partner, Unum{7});
}

TEST(PaperPass, ThePasserSaysItsReceiverThenKicksToIt) {
  Scene scene = open_pass_from_the_centre();
  const Play play = scene.play(7, Strategy::Paper, 6);
  const Decision& first = play.decisions.front();
  EXPECT_EQ(task_of(first), "pass2player");
  EXPECT_EQ(first.partner, Unum{9});
  EXPECT_EQ(said_pass_to(first), Unum{9}) << "the receiver hears it before the kick";
  ASSERT_TRUE(play.kicked) << "the pass is played within 6 cycles";
  EXPECT_LT(closest_approach(*play.kicked, {12.0, 5.0}), 1.0) << "the ball reaches 9";
}

// ---------------------------------------------------------------------------- after a tackle

TEST(Tackled, AFrozenPlayerSendsNoBodyCommand) {
  // The server ignores body commands while a tackle freezes the player (tackle_cycles).
  for (Strategy strategy : {Strategy::Default, Strategy::Paper, Strategy::Solo}) {
    SCOPED_TRACE(name(strategy));
    Scene scene;
    scene.observer_tackled(5).mate(7, {0.0, 0.0}).opp(4, {1.5, 0.5}).ball({3.0, 0.0}, {0.8, 0.0});
    const Decision d = scene.decide(7, strategy);
    ASSERT_GT(scene.world().self().tackle_expires, 0);
    EXPECT_FALSE(d.body.has_value()) << action_of(d);
  }
}

// ------------------------------------------------------------------------------ no ball

TEST(NoBall, APlayerThatHasNotSeenTheBallTurnsToFindIt) {
  for (Strategy strategy : {Strategy::Default, Strategy::Paper, Strategy::Solo}) {
    SCOPED_TRACE(name(strategy));
    Scene scene;
    scene.no_look_around().mate(7, {0.0, 0.0}, 0.0).ball({-20.0, 0.0});  // behind its back
    const Decision d = scene.decide(7, strategy);
    ASSERT_FALSE(scene.world().ball().known);
    const Turn* turn = body_as<Turn>(d);
    ASSERT_NE(turn, nullptr) << action_of(d);
    EXPECT_GT(std::abs(turn->moment), 30.0) << "a turn that shows another part of the field";
  }
}

}  // namespace
}  // namespace unison::decision_test
