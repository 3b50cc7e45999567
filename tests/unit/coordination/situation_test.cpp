// The situation of a view: who holds the ball, whose set play it is.
#include <gtest/gtest.h>

#include "helpers.hpp"
#include "unison/coordination/situation.hpp"

namespace unison::coordination {
namespace {

using test::mate;
using test::view;

class Situation : public ::testing::Test {
 protected:
  test::Env env;
  CoordParams p;
};

TEST_F(Situation, TeammateThatHandledTheBallHoldsItWithinTheBallsUncertainty) {
  const auto m = env.model();
  const double kick = m.type_of(mate(9, {})).kickable_area(m.prm().server.ball_size);
  // 9 is believed 0.4 + 0.6 m beyond its kickable area from the ball; 5 views it with a ball
  // estimate of sigma 0.8 m (some cycles old).
  std::vector<Mate> t{mate(1, {-50.0, 0.0}, 0.0, true), mate(5, {-20.0, 0.0}), mate(9, {0.0, 0.0})};
  auto v = view(5, t, {kick + 1.0, 0.0});
  v.ball_sigma = 0.8;
  EXPECT_FALSE(has_ball(v, *v.mate(9), m, p));  // not handling last cycle: the plain margin
  v.mates[2].previous = Task::Go2Ball;
  EXPECT_TRUE(has_ball(v, *v.mate(9), m, p));  // it went to the ball: it holds it
  v.ball_sigma = 0.3;
  EXPECT_FALSE(has_ball(v, *v.mate(9), m, p));  // a well-known ball: the plain margin again
  v.ball_sigma = 5.0;
  v.ball.pos = {kick + 0.4 + p.holder_sigma_max + 0.2, 0.0};
  EXPECT_FALSE(has_ball(v, *v.mate(9), m, p));  // at most holder_sigma_max
  v.ball.pos = {kick + 1.0, 0.0};
  v.ball.vel = {2.0, 0.0};
  EXPECT_FALSE(has_ball(v, *v.mate(9), m, p));  // a kicked ball is nobody's
  auto own = view(9, t, {kick + 1.0, 0.0});
  own.mates[2].previous = Task::Go2Ball;
  own.ball_sigma = 0.8;
  EXPECT_FALSE(has_ball(own, *own.mate(9), m, p));  // the viewer itself: its exact kickable area
}

TEST_F(Situation, OurRestartIncludesTheFreeKickAfterTheirFault) {
  EXPECT_FALSE(our_restart(PlayMode::PlayOn, Side::Left));
  EXPECT_TRUE(our_restart(PlayMode::KickInLeft, Side::Left));
  EXPECT_FALSE(our_restart(PlayMode::KickInLeft, Side::Right));
  EXPECT_TRUE(our_restart(PlayMode::GoalKickRight, Side::Right));
  // A fault of one side is the other side's free kick (rcssserver: offside_r -> free_kick_l).
  EXPECT_TRUE(our_restart(PlayMode::OffsideRight, Side::Left));
  EXPECT_FALSE(our_restart(PlayMode::OffsideRight, Side::Right));
  EXPECT_TRUE(our_restart(PlayMode::BackPassLeft, Side::Right));
  EXPECT_FALSE(our_restart(PlayMode::BeforeKickOff, Side::Left));
}

TEST_F(Situation, PhaseFollowsWhoReachesTheBallFirst) {
  const auto m = env.model();
  std::vector<Mate> t{mate(1, {-50.0, 0.0}, 0.0, true), mate(5, {-10.0, 0.0})};
  // A loose ball between 5 and an opponent: the nearer side has it.
  EXPECT_EQ(classify_phase(view(5, t, {-7.0, 0.0}, {}, {{10.0, 0.0}}), m, p), Phase::Offense);
  EXPECT_EQ(classify_phase(view(5, t, {7.0, 0.0}, {}, {{10.0, 0.0}}), m, p), Phase::Defense);
  // Without opponents the ball is ours; unseen, defend.
  EXPECT_EQ(classify_phase(view(5, t, {7.0, 0.0}), m, p), Phase::Offense);
  auto unseen = view(5, t, {7.0, 0.0});
  unseen.ball_known = false;
  EXPECT_EQ(classify_phase(unseen, m, p), Phase::Defense);
  // Set plays by the play mode.
  auto kick_in = view(5, t, {7.0, 34.0});
  kick_in.mode = PlayMode::KickInRight;
  EXPECT_EQ(classify_phase(kick_in, m, p), Phase::OppSetPlay);
}

}  // namespace
}  // namespace unison::coordination
