// The soccer instantiation on hand-built situations: priorities, feasibility, costs, ties, eq. 8.
#include <gtest/gtest.h>

#include "helpers.hpp"
#include "unison/coordination/feasibility.hpp"
#include "unison/coordination/pass_search.hpp"
#include "unison/coordination/priority_list.hpp"
#include "unison/coordination/situation.hpp"

namespace unison::coordination {
namespace {

using test::entry;
using test::mate;
using test::view;

/// A full team: goalie 1 in its goal, field players 2..11 spread over our half.
std::vector<Mate> team() {
  std::vector<Mate> t;
  t.push_back(mate(1, {-50.0, 0.0}, 0.0, true));
  const Vec2 pos[10] = {{-35, -15}, {-35, -5},  {-35, 5},  {-35, 15}, {-20, -10},
                        {-20, 10},  {-10, -20}, {-10, 20}, {-5, -5},  {-5, 5}};
  for (int i = 0; i < 10; ++i) t.push_back(mate(static_cast<Unum>(i + 2), pos[i]));
  return t;
}

int ball_handlers(const TeamAssignment& a) { return static_cast<int>(a.ball_handlers().size()); }

class Soccer : public ::testing::Test {
 protected:
  test::Env env;
  CoordParams p;
};

TEST_F(Soccer, HolderNearGoalShootsAndNobodyElseGoesToTheBall) {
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

TEST_F(Soccer, PassGoesToTheOpenReceiverWhoDecidesReceivePass) {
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

TEST_F(Soccer, BlockedLaneIsNotAPassTarget) {
  auto t = team();
  t[6].state.pos = {0.0, 0.0};
  t[10].state.pos = {15.0, 0.0};
  // Opponents on the line to 11 and close to every other forward teammate.
  const auto v = view(7, t, {0.4, 0.0}, {}, {{7.0, 0.2}});
  const auto m = env.model();
  const auto pc = best_pass(v, v.mates[6], m, p);
  if (pc) {
    EXPECT_NE(pc->receiver, 11);
  }
  const auto a = assign_team(v, m, test::formations(), p);
  if (entry(a, 7).task == Task::Pass2Player) {
    EXPECT_NE(entry(a, 7).partner, Unum{11});
  }
}

TEST_F(Soccer, WithoutTheBallNobodyShootsPassesOrDribbles) {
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

TEST_F(Soccer, ExactTieGoesToTheLowerNumber) {
  std::vector<Mate> t{mate(1, {-50, 0}, 0, true), mate(4, {0, -5}, 90.0), mate(9, {0, 5}, -90.0)};
  const auto v = view(9, t, {0.0, 0.0});
  const auto a = assign_team(v, env.model(), test::formations(), p);
  EXPECT_EQ(entry(a, 4).task, Task::Go2Ball);
  EXPECT_NE(entry(a, 9).task, Task::Go2Ball);
}

TEST_F(Soccer, NearTieOnGo2BallGoesToLastHandlerThenTheLowerNumber) {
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

TEST_F(Soccer, StuckRobotOnlyGetsUnstuckAndTheNextGoesToTheBall) {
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

TEST_F(Soccer, GoalieOnlyActionsAndPenaltyAreaRule) {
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

TEST_F(Soccer, StabilityBonusKeepsTheCurrentTask) {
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

TEST_F(Soccer, DefensePriorityList) {
  auto t = team();
  const std::vector<Vec2> opps{{-20.0, 0.0}, {-25.0, 8.0}, {-28.0, -8.0}, {-15.0, 20.0}};
  const auto v = view(2, t, {-19.5, 0.0}, {-0.5, 0.0}, opps);  // an opponent has the ball
  const auto m = env.model();
  ASSERT_EQ(classify_phase(v, m, p), Phase::Defense);
  const auto slots = priority_list(v, Phase::Defense, m, p);
  ASSERT_GE(slots.size(), 3u);
  EXPECT_EQ(slots[0].task, Task::Go2Ball);
  EXPECT_EQ(slots[1].task, Task::Block);
  EXPECT_EQ(slots[2].task, Task::Mark);
  EXPECT_EQ(slots.back().task, Task::Goalie);
  const auto a = assign_team(v, m, test::formations(), p);
  int marks = 0, blocks = 0;
  for (const auto& e : a.entries) {
    marks += e.task == Task::Mark;
    blocks += e.task == Task::Block;
  }
  EXPECT_EQ(blocks, 1);
  EXPECT_EQ(marks, 3);
  EXPECT_EQ(ball_handlers(a), 1);
}

TEST_F(Soccer, Eq8DetourAroundAnAssignedTarget) {
  const auto m = env.model();
  const Mate r = mate(5, {0.0, 0.0}, 0.0);
  const predictor::TargetState t{{20.0, 0.0}, Angle{}, 0.0};
  const std::vector<Vec2> on_path{{10.0, 0.3}}, off_path{{10.0, 8.0}};
  const double direct = m.cycles(r, t);
  EXPECT_DOUBLE_EQ(m.cycles_avoiding(r, t, off_path, 2.0), direct);
  const double around = m.cycles_avoiding(r, t, on_path, 2.0);
  EXPECT_GT(around, direct);
  std::printf("P direct %.2f cycles, via the intermediate state beside the obstacle %.2f cycles\n", direct,
              around);
}

TEST_F(Soccer, InterceptSearchMatchesTheProjector) {
  const auto m = env.model();
  const Mate r = mate(5, {0.0, 0.0}, 0.0);
  const auto still = m.intercept(r, BallState{{10.0, 0.0}, {}, {}}, 60);
  ASSERT_TRUE(still);
  EXPECT_NEAR(still->point.x, 10.0, 1e-9);
  EXPECT_GT(still->cycles, 5.0);
  EXPECT_LT(still->cycles, 14.0);
  // A ball rolling towards the player is met earlier, nearer.
  const auto coming = m.intercept(r, BallState{{10.0, 0.0}, {-1.0, 0.0}, {}}, 60);
  ASSERT_TRUE(coming);
  EXPECT_LT(coming->cycles, still->cycles);
  EXPECT_LT(coming->point.x, 10.0);
  std::printf("intercept: still ball %.2f cycles, incoming %.2f cycles at x=%.2f\n", still->cycles,
              coming->cycles, coming->point.x);
}

TEST_F(Soccer, OptimalAssignmentIsNoWorseAndKeepsOneBallHandler) {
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

TEST_F(Soccer, TaskNames) {
  for (Task t : {Task::Shoot2Goal, Task::Pass2Player, Task::Dribble, Task::ReceivePass, Task::Go2Ball,
                 Task::Offer4Pass, Task::GoHome, Task::ClearBall, Task::GetUnstuck, Task::Block, Task::Mark,
                 Task::Goalie, Task::SetPlay}) {
    auto back = parse_task(task_name(t));
    ASSERT_TRUE(back);
    EXPECT_EQ(*back, t);
  }
  EXPECT_EQ(task_name(Task::Go2Ball), "go2ball");
  EXPECT_FALSE(parse_task("fly"));
  EXPECT_TRUE(is_ball_handling(Task::ClearBall));
  EXPECT_FALSE(is_ball_handling(Task::ReceivePass));
}

// ------------------------------------------------------------------ silent passes (best_pass margin)

/// 7 holds the ball at the centre; 10 and 11 ahead on either side, `gap` metres of own-frame x
/// apart (11 the farther forward).
TeamView two_receivers(Unum viewer, double gap, bool hearing) {
  std::vector<Mate> t{mate(1, {-50.0, 0.0}, 0.0, true), mate(7, {0.0, 0.0}), mate(10, {12.0, -8.0}, 180.0),
                      mate(11, {12.0 + gap, 8.0}, 180.0)};
  auto v = view(viewer, t, {0.4, 0.0}, {}, {{30.0, 25.0}});
  v.hearing = hearing;
  return v;
}

TEST_F(Soccer, SilentPasserPassesOnlyToAClearlyBestReceiver) {
  const auto m = env.model();
  p.pass_silent_margin = 2.5;  // the rule as tried (off by default)
  p.pass_silent_slack = 0.8;
  int checked = 0;
  // Nearly tied candidates: without hearing 7 does not pass (two views could pick either) ...
  const auto tied = two_receivers(7, 0.5, false);
  EXPECT_FALSE(best_pass(tied, *tied.mate(7), m, p));
  EXPECT_NE(entry(assign_team(tied, m, test::formations(), p), 7).task, Task::Pass2Player);
  // ... while a receiver that hears the said receiver makes the same choice acceptable.
  const auto heard = two_receivers(7, 0.5, true);
  const auto ph = best_pass(heard, *heard.mate(7), m, p);
  ASSERT_TRUE(ph);
  EXPECT_EQ(ph->receiver, 11);
  checked += 3;
  // A clear best is passed to silently, and every other view predicts the same receiver.
  const auto clear = two_receivers(7, 4.0, false);
  const auto pc = best_pass(clear, *clear.mate(7), m, p);
  ASSERT_TRUE(pc);
  EXPECT_EQ(pc->receiver, 11);
  for (Unum viewer : {Unum{1}, Unum{10}, Unum{11}}) {
    const auto v = two_receivers(viewer, 4.0, false);
    const auto a = assign_team(v, m, test::formations(), p);
    EXPECT_EQ(entry(a, 7).task, Task::Pass2Player) << viewer;
    EXPECT_EQ(entry(a, 7).partner, Unum{11}) << viewer;
    EXPECT_EQ(entry(a, 11).task, Task::ReceivePass) << viewer;
    ++checked;
  }
  // The other views predict the passer's best candidate without the margin (it may see a clear
  // choice where they see a near tie): 11 expects the tied pass too.
  const auto tied11 = two_receivers(11, 0.5, false);
  const auto p11 = best_pass(tied11, *tied11.mate(7), m, p);
  ASSERT_TRUE(p11);
  EXPECT_EQ(p11->receiver, 11);
  ++checked;
  std::printf("%d silent-pass checks\n", checked);
}

TEST_F(Soccer, SilentPasserKeepsASlackOnTheReceiverTests) {
  const auto m = env.model();
  p.pass_silent_margin = 2.5;  // the rule as tried (off by default)
  p.pass_silent_slack = 0.8;
  // 11 alone ahead, an opponent just beyond receiver_free (by less than the slack): a heard pass
  // goes to 11, a silent one does not (another view may see the opponent within receiver_free).
  std::vector<Mate> t{mate(1, {-50.0, 0.0}, 0.0, true), mate(7, {0.0, 0.0}), mate(11, {15.0, 5.0}, 180.0)};
  const Vec2 opp{15.0 + p.receiver_free + 0.5 * p.pass_silent_slack, 5.0};  // behind it, off the lane
  auto v = view(7, t, {0.4, 0.0}, {}, {opp});
  v.hearing = true;
  const auto ph = best_pass(v, *v.mate(7), m, p);
  ASSERT_TRUE(ph);
  EXPECT_EQ(ph->receiver, 11);
  v.hearing = false;
  EXPECT_FALSE(best_pass(v, *v.mate(7), m, p));
  // With the opponent farther than the slack, the silent pass is played.
  auto far = view(7, t, {0.4, 0.0}, {}, {{15.0 + p.receiver_free + 2.0 * p.pass_silent_slack, 5.0}});
  const auto pf = best_pass(far, *far.mate(7), m, p);
  ASSERT_TRUE(pf);
  EXPECT_EQ(pf->receiver, 11);
}

TEST_F(Soccer, TeammateThatHandledTheBallHoldsItWithinTheBallsUncertainty) {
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

}  // namespace
}  // namespace unison::coordination
