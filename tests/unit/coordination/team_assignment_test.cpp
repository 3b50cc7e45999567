// The team assignment on hand-built situations: ball actions, ties, priorities, eq. 1 against eq. 3.
#include <gtest/gtest.h>

#include "helpers.hpp"
#include "unison/coordination/feasibility.hpp"
#include "unison/coordination/pass_search.hpp"
#include "unison/coordination/situation.hpp"

namespace unison::coordination {
namespace {

using namespace test;  // helpers.hpp: team, mate, view, entry, ball_handlers

class TeamAssignmentTest : public ::testing::Test {
 protected:
  test::Env env;
  CoordParams p;
};

TEST_F(TeamAssignmentTest, HolderNearGoalShootsAndNobodyElseGoesToTheBall) {
  auto t = team();
  t[9].state.pos = {38.0, 2.0};  // 10 holds the ball 14.5 m from the goal
  const auto v = view(1, t, {38.5, 2.0}, {}, {{45.0, 10.0}});
  const auto m = env.model();
  const auto a = assign_team(v, m, test::formations(), p);
  EXPECT_EQ(a.phase, Phase::Offense);
  EXPECT_EQ(entry(a, 10).task, Task::Shoot2Goal);
  EXPECT_EQ(ball_handlers(a), 1);
  EXPECT_EQ(entry(a, 1).task, Task::Goalie);
  for (const auto& e : a.entries) EXPECT_NE(e.task, Task::NoOperation) << e.unum;
}

TEST_F(TeamAssignmentTest, PassGoesToTheOpenReceiverWhoDecidesReceivePass) {
  auto t = team();
  t[6].state.pos = {0.0, 0.0};    // 7 holds the ball at the centre
  t[10].state.pos = {15.0, 5.0};  // 11 is ahead, free
  const auto v = view(7, t, {0.4, 0.0}, {}, {{3.0, -8.0}, {30.0, 20.0}});
  const auto m = env.model();
  const auto a = assign_team(v, m, test::formations(), p);
  ASSERT_EQ(entry(a, 7).task, Task::Pass2Player);
  ASSERT_TRUE(entry(a, 7).partner);
  const Unum k = *entry(a, 7).partner;
  EXPECT_EQ(entry(a, k).task, Task::ReceivePass);
  EXPECT_EQ(entry(a, k).partner, Unum{7});
  EXPECT_EQ(ball_handlers(a), 1);
  std::printf("pass 7 -> %d, receiver cost %.2f cycles\n", k, *entry(a, k).cost);
}

TEST_F(TeamAssignmentTest, WithoutTheBallNobodyShootsPassesOrDribbles) {
  const auto v = view(5, team(), {-12.0, 0.0}, {0.5, 0.0}, {{10.0, 0.0}});
  const auto m = env.model();
  for (const auto& r : v.mates) {
    EXPECT_FALSE(feasible_shoot(v, r, m, p));
    EXPECT_FALSE(best_pass(v, r, m, p));
    EXPECT_FALSE(feasible_dribble(v, r, m, p));
    EXPECT_FALSE(feasible_clear(v, r, m));
  }
  const auto a = assign_team(v, m, test::formations(), p);
  EXPECT_EQ(ball_handlers(a), 1);
  // The ball rolls towards 6 (-20, 10)? No: along y = 0 towards +x; 11 (-5, 5) and 10 (-5, -5)
  // meet it first, the lower number on the symmetric tie.
  const auto h = a.ball_handlers();
  ASSERT_EQ(h.size(), 1u);
  EXPECT_EQ(entry(a, h[0]).task, Task::Go2Ball);
  EXPECT_EQ(h[0], 10);
}

TEST_F(TeamAssignmentTest, ExactTieGoesToTheLowerNumber) {
  std::vector<Mate> t{mate(1, {-50, 0}, 0, true), mate(4, {0, -5}, 90.0), mate(9, {0, 5}, -90.0)};
  const auto v = view(9, t, {0.0, 0.0});
  const auto a = assign_team(v, env.model(), test::formations(), p);
  EXPECT_EQ(entry(a, 4).task, Task::Go2Ball);
  EXPECT_NE(entry(a, 9).task, Task::Go2Ball);
}

TEST_F(TeamAssignmentTest, NearTieOnGo2BallGoesToLastHandlerThenTheLowerNumber) {
  // 9 is a little nearer the ball than 4: within the near-tie window of go2ball.
  std::vector<Mate> t{mate(1, {-50, 0}, 0, true), mate(4, {0, -5.3}, 90.0), mate(9, {0, 5.0}, -90.0)};
  const auto m = env.model();
  CoordParams plain = p;
  plain.go2ball_tie_cycles = plain.go2ball_tie_share = 0.0;
  EXPECT_EQ(entry(assign_team(view(9, t, {0.0, 0.0}), m, test::formations(), plain), 9).task, Task::Go2Ball);
  // Near tie, nobody handled the ball last cycle: the lower number.
  auto a = assign_team(view(9, t, {0.0, 0.0}), m, test::formations(), p);
  EXPECT_EQ(entry(a, 4).task, Task::Go2Ball);
  EXPECT_NE(entry(a, 9).task, Task::Go2Ball);
  // 9 handled it last cycle: 9 keeps it.
  t[2].previous = Task::Go2Ball;
  a = assign_team(view(4, t, {0.0, 0.0}), m, test::formations(), p);
  EXPECT_EQ(entry(a, 9).task, Task::Go2Ball);
  EXPECT_NE(entry(a, 4).task, Task::Go2Ball);
}

TEST_F(TeamAssignmentTest, StuckRobotOnlyGetsUnstuckAndTheNextGoesToTheBall) {
  auto t = team();
  t[10].state.pos = {-2.0, 0.0};  // 11 is nearest to the ball ...
  t[10].stuck = true;             // ... but stuck
  const auto v = view(3, t, {0.0, 0.0});
  const auto m = env.model();
  EXPECT_TRUE(feasible_get_unstuck(v.mates[10]));
  EXPECT_FALSE(feasible_field_task(v.mates[10]));
  EXPECT_FALSE(has_ball(v, v.mates[10], m));
  const auto a = assign_team(v, m, test::formations(), p);
  EXPECT_EQ(entry(a, 11).task, Task::GetUnstuck);
  EXPECT_EQ(ball_handlers(a), 1);
  EXPECT_NE(a.ball_handlers()[0], 11);
}

TEST_F(TeamAssignmentTest, GoalieOnlyActionsAndPenaltyAreaRule) {
  auto t = team();
  const auto m = env.model();
  // Ball far away: the goalie guards, a field player goes.
  auto a = assign_team(view(1, t, {0.0, 0.0}), m, test::formations(), p);
  EXPECT_EQ(entry(a, 1).task, Task::Goalie);
  EXPECT_NE(a.ball_handlers().front(), 1);
  for (const auto& e : a.entries)
    if (e.unum != 1) {
      EXPECT_NE(e.task, Task::Goalie);
    }
  // Ball in our penalty area next to the goalie: the goalie goes.
  a = assign_team(view(1, t, {-47.0, 0.0}), m, test::formations(), p);
  EXPECT_EQ(entry(a, 1).task, Task::Go2Ball);
  EXPECT_FALSE(feasible_field_task(t[0]));
  EXPECT_TRUE(feasible_goalie(t[0]));
  EXPECT_FALSE(feasible_goalie(t[3]));
}

TEST_F(TeamAssignmentTest, StabilityBonusKeepsTheCurrentTask) {
  std::vector<Mate> t{mate(1, {-50, 0}, 0, true), mate(4, {0, -5.0}, 90.0), mate(9, {0, 5.6}, -90.0)};
  const auto m = env.model();
  auto a = assign_team(view(4, t, {0.0, 0.0}), m, test::formations(), p);
  EXPECT_EQ(entry(a, 4).task, Task::Go2Ball);  // 4 is nearer
  t[2].previous = Task::Go2Ball;               // but 9 was going for it
  a = assign_team(view(4, t, {0.0, 0.0}), m, test::formations(), p);
  EXPECT_EQ(entry(a, 9).task, Task::Go2Ball);
  p.stability_bonus = 0.0;  // (and no near-tie window, which prefers last cycle's handler too)
  p.go2ball_tie_cycles = p.go2ball_tie_share = 0.0;
  a = assign_team(view(4, t, {0.0, 0.0}), m, test::formations(), p);
  EXPECT_EQ(entry(a, 4).task, Task::Go2Ball);
}

TEST_F(TeamAssignmentTest, OptimalAssignmentIsNoWorseAndKeepsOneBallHandler) {
  auto t = team();
  const auto m = env.model();
  int cases = 0, with_ball = 0;
  for (double bx : {-30.0, -10.0, 0.0, 10.0, 30.0}) {
    const auto v = view(2, t, {bx, 3.0}, {0.3, -0.2}, {{bx + 5.0, 0.0}, {bx - 6.0, 9.0}});
    CoordParams po = p;
    po.method = Method::Optimal;
    const auto g = assign_team(v, m, test::formations(), p);
    const auto o = assign_team(v, m, test::formations(), po);
    // Eq. 1 knows no priorities: it may leave go2ball out when that lowers the sum.
    EXPECT_LE(ball_handlers(o), 1) << bx;
    EXPECT_EQ(ball_handlers(g), 1) << bx;
    EXPECT_LE(o.total, g.total + 1e-6) << bx;
    with_ball += ball_handlers(o);
    ++cases;
  }
  std::printf(
      "greedy vs optimal on %d situations: optimal total <= greedy; optimal sends someone to the ball in "
      "%d\n",
      cases, with_ball);
}

}  // namespace
}  // namespace unison::coordination
