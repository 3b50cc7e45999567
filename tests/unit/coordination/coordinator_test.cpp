// Mental simulation: every agent given the same inputs computes the same assignment; a
// teammate's view built from its key features changes its part; fallback without them.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "helpers.hpp"
#include "unison/coordination/coordinator.hpp"

namespace unison::coordination {
namespace {

using test::mate;
using test::view;

std::vector<Mate> random_team(std::mt19937& rng) {
  std::uniform_real_distribution<double> x(-45.0, 45.0), y(-30.0, 30.0), b(-180.0, 180.0);
  std::vector<Mate> t;
  t.push_back(mate(1, {-49.0, y(rng) * 0.1}, 0.0, true));
  for (Unum u = 2; u <= 11; ++u) t.push_back(mate(u, {x(rng), y(rng)}, b(rng)));
  return t;
}

TEST(MentalSimulation, SameInputsGiveTheSameAssignmentOnEveryAgent) {
  test::Env env;
  CoordParams p;
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> x(-45.0, 45.0), y(-30.0, 30.0), v(-1.5, 1.5);
  int situations = 0, compared = 0, compared_silent = 0;
  // Hearing: every agent's own assignment is the same. Silent: the viewer's own pass needs a
  // margin that the other views do not ask (best_pass), so only the simulated team (each
  // teammate's part from its own view) is the same on every agent.
  for (int trial = 0; trial < 80; ++trial) {
    const bool hearing = trial % 2 == 0;
    const auto t = random_team(rng);
    std::vector<Vec2> opps;
    for (int i = 0; i < 8; ++i) opps.push_back({x(rng), y(rng)});
    Vec2 ball{x(rng), y(rng)};
    if (trial % 3 == 0)
      ball = t[static_cast<std::size_t>(2 + trial % 9)].state.pos + Vec2{0.3, 0.0};  // someone holds it
    const Vec2 bv = trial % 3 == 0 ? Vec2{} : Vec2{v(rng), v(rng)};
    std::optional<TeamAssignment> first;
    std::optional<std::vector<Entry>> first_team;
    for (Unum agent = 1; agent <= 11; ++agent) {
      auto own = view(agent, t, ball, bv, opps);
      own.hearing = hearing;
      std::vector<TeamView> mates;
      for (const auto& m : own.mates)
        if (m.unum != agent) {
          mates.push_back(view(m.unum, t, ball, bv, opps));
          mates.back().hearing = hearing;
        }
      const auto m = env.model();  // each agent its own cost model (cache)
      const auto a = assign_team(own, m, test::formations(), p);
      const auto d = simulate_team(own, mates, m, test::formations(), p, /*always_recompute=*/true);
      if (!first) {
        first = a;
        first_team = d.team;
        EXPECT_LE(a.ball_handlers().size(), 1u) << "trial " << trial;
        if (a.ball_handlers().size() > 1)
          for (const auto& e : a.entries)
            std::printf("  %d %s cost %.2f pos %.1f %.1f ball %.1f %.1f\n", e.unum,
                        std::string(task_name(e.task)).c_str(), e.cost.value_or(-1),
                        own.mate(e.unum)->state.pos.x, own.mate(e.unum)->state.pos.y, ball.x, ball.y);
        continue;
      }
      ASSERT_EQ(a.entries.size(), first->entries.size());
      for (std::size_t i = 0; i < a.entries.size(); ++i) {
        EXPECT_EQ(d.team[i].task, (*first_team)[i].task) << "trial " << trial << " agent " << agent;
        EXPECT_EQ(d.team[i].partner, (*first_team)[i].partner);
        if (!hearing) {
          ++compared_silent;
          continue;
        }
        EXPECT_EQ(a.entries[i].task, first->entries[i].task) << "trial " << trial << " agent " << agent;
        EXPECT_EQ(a.entries[i].partner, first->entries[i].partner);
        EXPECT_EQ(a.entries[i].cost, first->entries[i].cost);
        ++compared;
      }
      EXPECT_FALSE(d.yielded);
    }
    ++situations;
  }
  std::printf(
      "%d situations x 11 agents: %d team entries compared (hearing), %d simulated ones (silent), all "
      "equal\n",
      situations, compared, compared_silent);
}

TEST(MentalSimulation, TeammateViewWithItsOwnBallChangesItsPart) {
  test::Env env;
  CoordParams p;
  std::vector<Mate> t{mate(1, {-49, 0}, 0, true), mate(4, {0, -6}, 90.0), mate(9, {0, 6}, -90.0)};
  // I (4) believe the ball is nearer to me; 9 said the ball is at y = +3.
  const auto own = view(4, t, {0.0, -3.0});
  auto v9 = own;
  v9.viewer = 9;
  v9.ball.pos = {0.0, 3.0};
  const auto m = env.model();
  const std::vector<TeamView> mates{view(1, t, {0.0, -3.0}), v9};
  const auto d = simulate_team(own, mates, m, test::formations(), p);
  EXPECT_EQ(d.views_computed, 1);  // only 9's view differs from mine
  // In my view I go; in 9's view 9 goes: a conflict, resolved by the better claim (cost in each
  // claimant's own view; symmetric here, so the lower number keeps it).
  const auto e9 = std::find_if(d.team.begin(), d.team.end(), [](const Entry& e) { return e.unum == 9; });
  ASSERT_NE(e9, d.team.end());
  EXPECT_EQ(e9->task, Task::Go2Ball);
  EXPECT_EQ(d.mine.task, Task::Go2Ball);
  EXPECT_FALSE(d.yielded);
  // From 9's side the same two views give: 9 yields to 4.
  const std::vector<TeamView> mates9{view(1, t, {0.0, 3.0}), own};
  const auto d9 = simulate_team(v9, mates9, m, test::formations(), p);
  EXPECT_TRUE(d9.yielded);
  EXPECT_NE(d9.mine.task, Task::Go2Ball);
}

TEST(MentalSimulation, WithoutKeyFeaturesTheOwnEstimateIsUsed) {
  test::Env env;
  CoordParams p;
  std::vector<Mate> t{mate(1, {-49, 0}, 0, true), mate(4, {0, -6}, 90.0), mate(9, {0, 6}, -90.0)};
  const auto own = view(4, t, {0.0, -3.0});
  const auto m = env.model();
  const auto d = simulate_team(own, {}, m, test::formations(), p);
  EXPECT_EQ(d.views_computed, 0);
  EXPECT_EQ(d.team.size(), 3u);
  EXPECT_EQ(d.mine.task, Task::Go2Ball);
  EXPECT_NE(d.team[2].task, Task::Go2Ball);
}

}  // namespace
}  // namespace unison::coordination

// ------------------------------------------------------------------ said intents (claims on the ball)
namespace unison::coordination {
namespace {

using test::mate;
using test::view;

Claim claim(int age, double cost, std::optional<Unum> pass_to = std::nullopt) {
  return Claim{age, true, cost, pass_to};
}

/// Two field players about equally far from a loose ball (4 a little nearer), the goalie far.
std::vector<Mate> two_chasers() {
  return {mate(1, {-49, 0}, 0, true), mate(4, {0, -5}, 90.0), mate(9, {0, 5.5}, -90.0)};
}

TeamDecision decide_for(Unum me, std::vector<Mate> t, const test::Env& env, const CostModel& m,
                        Vec2 ball = {0, 0}, Vec2 vel = {}) {
  (void)env;
  auto own = view(me, std::move(t), ball, vel);
  own.claims_on = true;
  own.time = 101;  // a handler speaking cycle (handler_slot)
  return simulate_team(own, {}, m, test::formations(), CoordParams{});
}

TEST(Claims, BothClaimantsOfOneCycleAgreeOnOneHandler) {
  // Both said "I go to the ball" last cycle: each compares the same two said costs, so exactly
  // one keeps it, whichever agent computes it, for every pair of costs (ties: lower number).
  test::Env env;
  const auto m = env.model();
  int pairs = 0;
  for (double c4 : {3.0, 5.0, 8.0})
    for (double c9 : {3.0, 5.0, 8.0}) {
      auto t = two_chasers();
      t[1].claim = claim(0, c4);
      t[2].claim = claim(0, c9);
      const auto d4 = decide_for(4, t, env, m);
      const auto d9 = decide_for(9, t, env, m);
      const bool h4 = is_ball_handling(d4.mine.task), h9 = is_ball_handling(d9.mine.task);
      EXPECT_NE(h4, h9) << c4 << " " << c9;
      EXPECT_EQ(h4, c4 < c9 || (c4 == c9));  // 4 < 9 keeps a tie
      ++pairs;
    }
  std::printf("%d pairs of said costs: exactly one of the two claimants handles the ball in each\n", pairs);
}

TEST(Claims, NewcomerYieldsToClaimantUnlessClearlyFasterThenChallenges) {
  test::Env env;
  const auto m = env.model();
  // 4 is nearer in its own view, but 9 said it goes at cost 6: 4 is not faster by the margin.
  auto t = two_chasers();
  t[2].claim = claim(0, 6.0);
  const auto d = decide_for(4, t, env, m);
  EXPECT_TRUE(d.yielded);
  EXPECT_FALSE(is_ball_handling(d.mine.task));
  EXPECT_FALSE(d.challenge);
  // 9 said cost 30 (e.g. it ran the wrong way): 4 challenges (says its claim) and goes next cycle.
  t[2].claim = claim(0, 30.0);
  const auto d2 = decide_for(4, t, env, m);
  EXPECT_TRUE(d2.yielded);
  ASSERT_TRUE(d2.challenge.has_value());
  EXPECT_LT(*d2.challenge + CoordParams{}.claim_take_margin, 30.0 - 1.0);
  // Next cycle both claims are one cycle old: the challenger's lower cost wins on both sides.
  auto t2 = two_chasers();
  t2[1].claim = claim(0, *d2.challenge);
  t2[2].claim = claim(0, 30.0);
  EXPECT_EQ(decide_for(4, t2, env, m).mine.task, Task::Go2Ball);
  EXPECT_FALSE(is_ball_handling(decide_for(9, t2, env, m).mine.task));
}

TEST(Claims, IncumbentKeepsTheBallWhileNobodyElseClaims) {
  test::Env env;
  const auto m = env.model();
  // 9 said it goes; its own view now prefers 4, who has not said anything: 9 keeps it (4, hearing
  // 9, yields), so that the ball is never left to nobody.
  auto t = two_chasers();
  t[2].claim = claim(0, 7.0);
  const auto d9 = decide_for(9, t, env, m);
  EXPECT_TRUE(d9.kept);
  EXPECT_EQ(d9.mine.task, Task::Go2Ball);
  const auto d4 = decide_for(4, t, env, m);
  EXPECT_FALSE(is_ball_handling(d4.mine.task));
  // Without communication the own view decides alone: 4 goes, 9 does not.
  auto own4 = view(4, t, {0, 0});
  const auto off = simulate_team(own4, {}, m, test::formations(), CoordParams{});
  EXPECT_EQ(off.mine.task, Task::Go2Ball);
}

TEST(Claims, AnIncumbentThatMayNoLongerPlayTheBallGoesOnForTheCycleOfItsHandoff) {
  test::Env env;
  const auto m = env.model();
  // The goalie said it goes; the ball now runs out of the penalty area, where it may not play it,
  // towards 4, which yields to the goalie's claim: the goalie goes on this cycle and hands the
  // ball to 4.
  std::vector<Mate> t{mate(1, {-47, 0}, 0, true), mate(4, {-22, 2}, 180.0), mate(9, {0, 5}, 180.0)};
  t[0].claim = claim(0, 3.0);
  const Vec2 ball{-37, 0}, vel{1.6, 0.0};
  const auto d1 = decide_for(1, t, env, m, ball, vel);
  EXPECT_TRUE(d1.kept);
  EXPECT_EQ(d1.mine.task, Task::Go2Ball);
  ASSERT_TRUE(d1.release_to.has_value());
  EXPECT_EQ(*d1.release_to, 4);
  EXPECT_FALSE(is_ball_handling(decide_for(4, t, env, m, ball, vel).mine.task));
  // A ball that stays in the area the goalie simply keeps, until 4 says it takes it.
  const auto inside = decide_for(1, t, env, m, {-44, 0}, {0.3, 0.0});
  EXPECT_FALSE(inside.release_to.has_value());
}

TEST(Claims, AStuckClaimantHandsTheBallToItsViewsHandlerAndTheOthersYieldToThat) {
  test::Env env;
  const auto m = env.model();
  // 4 said it goes, then got stuck (Δ): the others yield to its claim until they learn of it, so
  // it says a handoff to the teammate its view sends to the ball now, instead of leaving the
  // ball to nobody.
  auto t = two_chasers();
  t.push_back(mate(6, {-12, 0}, 0.0));
  t[1].claim = claim(0, 4.0);
  t[1].stuck = true;
  const auto d4 = decide_for(4, t, env, m);
  EXPECT_EQ(d4.mine.task, Task::GetUnstuck);
  ASSERT_TRUE(d4.release_to.has_value());
  EXPECT_EQ(*d4.release_to, 9);
  // Next cycle (its handoff heard, as after a tackle): 9 takes the ball, 6 leaves it to 9.
  t[1].claim = Claim{0, true, 0.0, 9, true};
  const auto d9 = decide_for(9, t, env, m, {0, 0}, {0.0, -0.2});
  EXPECT_EQ(d9.mine.task, Task::Go2Ball);
  EXPECT_EQ(d9.took_over, TakeOver::PassPlayed);
  // 6, which its own view now finds nearer than 9, leaves the ball to 9 all the same.
  auto t6 = t;
  t6[3].state.pos = {-1.0, -4.0};
  EXPECT_EQ(
      assign_team(view(6, t6, {0, 0}, {0.0, -0.2}), m, test::formations(), CoordParams{}).ball_handlers(),
      std::vector<Unum>{6});
  EXPECT_FALSE(is_ball_handling(decide_for(6, t6, env, m, {0, 0}, {0.0, -0.2}).mine.task));
  // A stuck player that had not claimed the ball hands nothing over.
  t[1].claim.reset();
  EXPECT_FALSE(decide_for(4, t, env, m).release_to.has_value());
}

TEST(Claims, SilentHandlerIsTakenOverOnlyAfterTakeoverBeliefCycles) {
  test::Env env;
  const auto m = env.model();
  // (takeover_belief 2; the default 1 takes over after one cycle.) 4 is the handler of 9's view and was
  // believed to handle the ball last cycle, but said nothing. One cycle of belief may be last cycle's
  // simulation error while 4 only now starts (it had no slot to say so yet): 9 waits. After two cycles 4's
  // claim would have been heard: 9 takes it.
  auto t = two_chasers();
  t[1].previous = Task::Go2Ball;
  t[1].handling_for = 1;
  CoordParams p;
  p.takeover_belief = 2;
  const auto decide9 = [&] {
    auto own = view(9, t, {0, 0});
    own.claims_on = true;
    own.time = 101;
    return simulate_team(own, {}, m, test::formations(), p);
  };
  const auto wait = decide9();
  EXPECT_FALSE(is_ball_handling(wait.mine.task));
  EXPECT_EQ(wait.took_over, TakeOver::None);
  t[1].handling_for = 2;
  const auto take = decide9();
  EXPECT_EQ(take.mine.task, Task::Go2Ball);
  EXPECT_EQ(take.took_over, TakeOver::SilentHandler);
}

TEST(Claims, AYieldToAStandingClaimIsNoEvidenceOfASilentHandler) {
  // 4 said nothing while 9's claim stood: 4 yields to it whatever its view says, so the cycle does
  // not count towards 4's silent handling. 9, the claimant, and any teammate when nobody claims
  // (or only a pass is said, or the claims are off) count as before.
  auto t = two_chasers();
  t[2].claim = claim(0, 6.0);
  auto own = view(1, t, {0, 0});
  own.claims_on = true;
  EXPECT_TRUE(yields_to_standing_claim(own, 4));
  EXPECT_FALSE(yields_to_standing_claim(own, 9));
  own.claims_on = false;
  EXPECT_FALSE(yields_to_standing_claim(own, 4));
  t[2].claim = claim(0, 6.0, 4);
  own = view(1, t, {0, 0});
  own.claims_on = true;
  EXPECT_FALSE(yields_to_standing_claim(own, 4));
  t[2].claim.reset();
  own = view(1, t, {0, 0});
  own.claims_on = true;
  EXPECT_FALSE(yields_to_standing_claim(own, 4));
}

TEST(Claims, SilenceCountsOnlyAfterAHandlerSlot) {
  test::Env env;
  const auto m = env.model();
  // 4 is the handler of 9's view, believed to handle the ball last cycle only, and said nothing.
  // Last cycle was a round-robin one (time - 1 divisible by 3): a ball handler does not speak
  // then, so 4 may have started to go in it and its claim comes only now; 9 does not take over
  // (both would go). Last cycle a handler slot: 4 would have said its claim, its silence counts
  // and 9 takes the ball. Two cycles of belief always include a handler slot.
  auto t = two_chasers();
  t[1].previous = Task::Go2Ball;
  t[1].handling_for = 1;
  const auto decide9 = [&](Cycle time) {
    auto own = view(9, t, {0, 0});
    own.claims_on = true;
    own.time = time;
    return simulate_team(own, {}, m, test::formations(), CoordParams{});
  };
  int checked = 0;
  for (Cycle time : {Cycle{100}, Cycle{103}, Cycle{160}}) {  // time - 1 round-robin
    ASSERT_FALSE(handler_slot(time - 1));
    const auto wait = decide9(time);
    EXPECT_FALSE(is_ball_handling(wait.mine.task)) << time;
    EXPECT_EQ(wait.took_over, TakeOver::None) << time;
    ++checked;
  }
  for (Cycle time : {Cycle{101}, Cycle{102}, Cycle{104}}) {  // time - 1 a handler slot
    ASSERT_TRUE(handler_slot(time - 1));
    const auto take = decide9(time);
    EXPECT_EQ(take.mine.task, Task::Go2Ball) << time;
    EXPECT_EQ(take.took_over, TakeOver::SilentHandler) << time;
    ++checked;
  }
  t[1].handling_for = 2;
  const auto take = decide9(100);
  EXPECT_EQ(take.mine.task, Task::Go2Ball);
  EXPECT_EQ(take.took_over, TakeOver::SilentHandler);
  ++checked;
  // With a claim of 4 heard nobody takes over, whatever the slot.
  t[1].claim = claim(0, 4.0);
  EXPECT_EQ(decide9(101).took_over, TakeOver::None);
  ++checked;
  std::printf("silent-handler takeover cases checked: %d\n", checked);
}

TEST(Claims, AClearingKickerClaimsTheBallItSentOnlyWhenItsViewHasItChaseIt) {
  test::Env env;
  const auto m = env.model();
  // 9 clears the ball from its foot; 4 is 22 m away. Sent into the space beside 9, 9's view has 9
  // chase it: it claims it at the predicted cost. Sent towards 4, 4 goes: no claim.
  const std::vector<Mate> t{mate(1, {-49, 0}, 0, true), mate(4, {30, -10}, 180.0), mate(9, {10, 0}, 90.0)};
  const Vec2 foot{10.5, 0.0};
  const double decay = env.sp.ball_decay;
  const auto claim_of = [&](Vec2 vel) {
    return claim_after_kick(view(9, t, foot), BallState{foot, vel}, decay, m, test::formations(),
                            CoordParams{});
  };
  const auto beside = claim_of({0.0, 1.6});
  ASSERT_TRUE(beside.has_value());
  EXPECT_GT(*beside, 3.0);
  EXPECT_LT(*beside, 40.0);
  const Vec2 to4 = (Vec2{30, -10} - foot).with_length(2.2);
  EXPECT_FALSE(claim_of(to4).has_value());
  // Not in play: no claim.
  auto stopped = view(9, t, foot);
  stopped.mode = PlayMode::KickInLeft;
  EXPECT_FALSE(
      claim_after_kick(stopped, BallState{foot, {0.0, 1.6}}, decay, m, test::formations(), CoordParams{}));
  std::printf("clearing kicker's claim: %.2f cycles into the space beside it, none towards a teammate\n",
              *beside);
}

TEST(Claims, RestartKickerWithTheBallAtItsFootIsNotTakenOver) {
  test::Env env;
  const auto m = env.model();
  // 4 took our restart kick and dribbles on (the compound kick, legal while it has not dashed):
  // the ball is at its foot, it said no claim in the set play. 9 does not take the ball over
  // from it (both would be on the ball); once the ball has left 4 (RestartKick::Done, barred in
  // every view) 9's own view gives it the ball.
  auto t = two_chasers();
  t[1].previous = Task::Dribble;
  t[1].handling_for = 1;
  t[1].restart = RestartKick::Compound;
  const auto decide9 = [&](Vec2 ball) {
    auto own = view(9, t, ball);
    own.claims_on = true;
    own.time = 101;  // a handler slot: silence would count
    return simulate_team(own, {}, m, test::formations(), CoordParams{});
  };
  const auto wait = decide9({0.0, -4.6});
  EXPECT_FALSE(is_ball_handling(wait.mine.task));
  EXPECT_EQ(wait.took_over, TakeOver::None);
  ASSERT_FALSE(wait.own.ball_handlers().empty());
  EXPECT_EQ(wait.own.ball_handlers().front(), Unum{4});
  t[1].restart = RestartKick::Done;
  const auto go = decide9({0.0, -3.0});
  EXPECT_EQ(go.mine.task, Task::Go2Ball);
}

TEST(Claims, SaidPassPartnerIsTheReceiverInEveryView) {
  test::Env env;
  const auto m = env.model();
  // 4 holds the ball; two receivers ahead. In 4's own view it may prefer either; having said
  // "pass to 10", every other agent's view gives 10 receive_pass for 4.
  std::vector<Mate> t{mate(1, {-49, 0}, 0, true), mate(4, {0, 0}, 0.0), mate(9, {12, -8}, 180.0),
                      mate(10, {12, 8}, 180.0)};
  t[1].claim = claim(0, 0.0, Unum{10});
  int views = 0;
  for (Unum agent : {Unum{1}, Unum{9}, Unum{10}}) {
    auto own = view(agent, t, {0.4, 0.0});
    own.claims_on = true;
    const auto a = assign_team(own, m, test::formations(), CoordParams{});
    EXPECT_EQ(test::entry(a, 4).task, Task::Pass2Player) << agent;
    EXPECT_EQ(test::entry(a, 4).partner, Unum{10}) << agent;
    EXPECT_EQ(test::entry(a, 10).task, Task::ReceivePass) << agent;
    EXPECT_EQ(test::entry(a, 10).partner, Unum{4}) << agent;
    ++views;
  }
  // A pass claim does not make its receiver yield the ball once the pass flies.
  auto t2 = t;
  auto own10 = view(10, t2, {6.0, 4.0}, {1.5, 1.0});
  own10.claims_on = true;
  own10.time = 101;
  const auto d10 = simulate_team(own10, {}, m, test::formations(), CoordParams{});
  EXPECT_FALSE(d10.yielded);
  EXPECT_EQ(d10.mine.task, Task::Go2Ball);
  std::printf("%d views agree on the said receiver\n", views);
}

}  // namespace
}  // namespace unison::coordination

// ------------------------------------------------------------------ the cycle after a pass
namespace unison::coordination {
namespace {

using test::mate;
using test::view;

/// 4 passes to 9 (said last cycle); the ball is 1 m from 4, still within what the others' views
/// count as 4 holding it (kickable area + the holder margin), 6 is a third field player.
struct PassScene {
  std::vector<Mate> mates() const {
    std::vector<Mate> t{mate(1, {-49, 0}, 0, true), mate(4, {0, 0}, 0.0), mate(6, {2, -9}, 90.0),
                        mate(9, {14, 4}, 180.0)};
    t[1].claim = Claim{0, true, 0.0, Unum{9}};
    t[1].previous = Task::Pass2Player;
    t[3].previous = Task::ReceivePass;
    t[3].previous_partner = 4;
    return t;
  }
  TeamDecision decide(Unum me, Vec2 ball_vel, const CostModel& m) const {
    auto own = view(me, mates(), {0.9, 0.3}, ball_vel);
    own.claims_on = true;
    own.time = 101;
    return simulate_team(own, {}, m, test::formations(), CoordParams{});
  }
};

TEST(PassPlayed, TheReceiverGoesToTheKickedBallTheOthersLeaveIt) {
  test::Env env;
  const auto m = env.model();
  const PassScene s;
  // Held (the pass_prepare cycle): 4 holds the ball in 9's view, 9 waits for the pass.
  const auto held = s.decide(9, {0.0, 0.0}, m);
  EXPECT_EQ(held.mine.task, Task::ReceivePass);
  EXPECT_FALSE(pass_played(view(9, s.mates(), {0.9, 0.3}), held.mine, m, CoordParams{}));
  // Kicked (the passer said the post-kick ball): 9's view still counts 4 at the ball (pass2player,
  // receive_pass), but the ball flies: 9 goes to it.
  // The first kick of a multi-kick pass moves the ball fast but not towards 9 (the passer kicks
  // again next cycle): 9 keeps waiting for the pass.
  EXPECT_EQ(s.decide(9, {0.2, -1.2}, m).mine.task, Task::ReceivePass);
  const Vec2 kicked{1.9, 0.55};
  const auto d9 = s.decide(9, kicked, m);
  EXPECT_EQ(test::entry(d9.own, 9).task, Task::ReceivePass);
  EXPECT_EQ(d9.mine.task, Task::Go2Ball);
  EXPECT_EQ(d9.took_over, TakeOver::PassPlayed);
  // The third player does not go (the passer's claim), so exactly one of 6 and 9 handles it.
  const auto d6 = s.decide(6, kicked, m);
  EXPECT_FALSE(is_ball_handling(d6.mine.task));
  std::printf("pass played: held -> %s, kicked -> %s (own view %s), third -> %s\n",
              std::string(task_name(held.mine.task)).c_str(), std::string(task_name(d9.mine.task)).c_str(),
              std::string(task_name(test::entry(d9.own, 9).task)).c_str(),
              std::string(task_name(d6.mine.task)).c_str());
}

TEST(PassPlayed, AHandoffIsTheReceiversBallWhereverItHeads) {
  test::Env env;
  const auto m = env.model();
  // 4 cleared (or tackled) the ball away, not towards 9, and said a handoff to 9: 9 goes to it,
  // where a plain pass claim with that ball (the first kick of a multi-kick pass) leaves 9 waiting.
  const PassScene s;
  const Vec2 away{0.2, -1.9};
  const auto decide_at = [&](Unum me, bool handoff) {
    auto t = s.mates();
    t[1].claim->handoff = handoff;
    auto own = view(me, t, {0.9, 0.3}, away);
    own.claims_on = true;
    own.time = 101;
    return simulate_team(own, {}, m, test::formations(), CoordParams{});
  };
  EXPECT_EQ(decide_at(9, false).mine.task, Task::ReceivePass);
  const auto d9 = decide_at(9, true);
  EXPECT_EQ(d9.mine.task, Task::Go2Ball);
  EXPECT_EQ(d9.took_over, TakeOver::PassPlayed);
  // The third player leaves the ball to 9 (the handoff claim stands for it).
  EXPECT_FALSE(is_ball_handling(decide_at(6, true).mine.task));
}

TEST(PassPlayed, TheSaidReceiverGoesEvenWhenItsOwnViewNoLongerHasThePass) {
  test::Env env;
  const auto m = env.model();
  // The ball has flown 3 m from 4 towards 9: in 9's view nobody holds it any more, so its own
  // assignment has no pass (no receive_pass) and the ball goes to 6, nearer it now. 4 said last
  // cycle it passes to 9: 9 goes to the pass, 6 yields to 4's claim.
  const PassScene s;
  const auto decide_at = [&](Unum me) {
    auto t = s.mates();
    t[2].state.pos = {6.5, 2.6};  // 6 on the ball's path
    auto own = view(me, t, {3.5, 1.0}, {1.9, 0.55});
    own.claims_on = true;
    own.time = 101;
    return simulate_team(own, {}, m, test::formations(), CoordParams{});
  };
  const auto d9 = decide_at(9);
  EXPECT_NE(test::entry(d9.own, 9).task, Task::ReceivePass);
  EXPECT_EQ(d9.mine.task, Task::Go2Ball);
  EXPECT_EQ(d9.took_over, TakeOver::PassPlayed);
  EXPECT_FALSE(is_ball_handling(decide_at(6).mine.task));
  std::printf("pass played, ball already away from the passer: said receiver -> %s (own view %s)\n",
              std::string(task_name(d9.mine.task)).c_str(),
              std::string(task_name(test::entry(d9.own, 9).task)).c_str());
}

TEST(PassPlayed, OurRestartKickerHandsTheBallItDribbledToTheTeammateItsViewSendsToIt) {
  test::Env env;
  const auto m = env.model();
  // 4 took our kick-in and dribbles the ball ahead (+y), away from 9 and 6: the kick leaves it, and
  // then it may not touch the ball before another player. Its own view, with the ball one step on
  // and itself barred, sends 9 (clearly nearer than 6): it says the kick as a pass to 9.
  std::vector<Mate> t{mate(1, {-49, 0}, 0, true), mate(4, {0, 0}, 90.0), mate(6, {-8, 13}, -90.0),
                      mate(9, {5, 9}, -90.0)};
  t[1].previous = Task::Dribble;
  t[1].restart = RestartKick::Compound;
  const Vec2 foot{0.0, 0.6};
  const BallState kicked{foot, {0.0, 0.75}};  // a dribble: slower than claim_hold_speed next step
  const double decay = env.sp.ball_decay;
  const auto to = handoff_after_kick(view(4, t, foot), kicked, decay, m, test::formations(), CoordParams{});
  ASSERT_TRUE(to.has_value());
  EXPECT_EQ(*to, Unum{9});
  // The kick-in itself (our set play: play_on from the next cycle) is handed off alike, not the
  // opponents' restart nor our goal kick (its ball is in play only outside the penalty area).
  const auto in_mode = [&](PlayMode mode) {
    auto v = view(4, t, foot);
    v.mode = mode;
    return handoff_after_kick(v, kicked, decay, m, test::formations(), CoordParams{});
  };
  EXPECT_EQ(in_mode(PlayMode::KickInLeft), std::optional<Unum>{9});
  EXPECT_FALSE(in_mode(PlayMode::KickInRight));
  EXPECT_FALSE(in_mode(PlayMode::GoalKickLeft));
  // Next cycle, having heard the pass claim: 9 goes to the ball although it is slow and does not
  // head for it, 6 yields to the claim although the kicker is barred from the ball.
  t[1].restart = RestartKick::Done;
  t[1].claim = Claim{0, true, 0.0, Unum{9}};
  const auto decide = [&](Unum me) {
    auto own = view(me, t, kicked.pos + kicked.vel, kicked.vel * decay);
    own.claims_on = true;
    own.time = 101;
    return simulate_team(own, {}, m, test::formations(), CoordParams{});
  };
  const auto d9 = decide(9);
  EXPECT_EQ(d9.mine.task, Task::Go2Ball);
  EXPECT_EQ(d9.took_over, TakeOver::PassPlayed);
  const auto d6 = decide(6);
  EXPECT_FALSE(is_ball_handling(d6.mine.task));
  EXPECT_FALSE(is_ball_handling(decide(4).mine.task));
  std::printf("restart handoff: to %d; receiver -> %s, third -> %s\n", *to,
              std::string(task_name(d9.mine.task)).c_str(), std::string(task_name(d6.mine.task)).c_str());
}

TEST(RestartKicker, AKickerThatClaimsTheBallAgainSawAnotherTouchIt) {
  // 9's restart kick left it: in 7's view it is barred (RestartKick::Done) until another player
  // touches the ball. 9's own view bars it alike, so a claim on the ball from 9 means that its
  // view saw the touch that 7's missed: 7 lifts the bar (Coordinator::decide). Its handoff (a
  // pass claim), an older claim or a say that it does not handle the ball lift nothing.
  Mate k = mate(9, {0.5, 0});
  EXPECT_FALSE(kicker_claims_free_ball(k));
  k.claim = Claim{0, true, 4.0, std::nullopt};
  EXPECT_TRUE(kicker_claims_free_ball(k));
  k.claim = Claim{0, true, 0.0, Unum{7}};
  EXPECT_FALSE(kicker_claims_free_ball(k));
  k.claim = Claim{1, true, 4.0, std::nullopt};
  EXPECT_FALSE(kicker_claims_free_ball(k));
  k.claim = Claim{0, false, 0.0, std::nullopt};
  EXPECT_FALSE(kicker_claims_free_ball(k));
}

}  // namespace
}  // namespace unison::coordination

// ------------------------------------------------------------------ before any claim is said
namespace unison::coordination {
namespace {

using test::mate;
using test::view;

/// `me`'s decision when its own view has the ball at `mine` and its simulation of the other
/// chaser's view has it at `theirs` (the other said its ball more precisely), nobody said a claim.
TeamDecision silent_decide(Unum me, std::vector<Mate> t, const CostModel& m, Vec2 mine, Vec2 theirs,
                           int silent_yields = 0) {
  auto own = view(me, t, mine);
  own.claims_on = true;
  own.hearing = true;
  own.time = 101;
  own.silent_yields = silent_yields;
  const Unum other = me == 4 ? 9 : 4;
  auto vj = view(other, t, theirs);
  vj.claims_on = true;
  vj.hearing = true;
  vj.time = 101;
  vj.ball_sigma = 0.05;
  const std::vector<TeamView> views{vj};
  return simulate_team(own, views, m, test::formations(), CoordParams{});
}

std::vector<Mate> silent_chasers() {
  return {mate(1, {-49, 0}, 0, true), mate(4, {0, -5}, 90.0), mate(9, {0, 5}, -90.0)};
}

TEST(SilentNewcomers, TwoNewcomersThatSeeEachOtherGoLeaveTheBallToExactlyOne) {
  test::Env env;
  const auto m = env.model();
  // 4's ball is nearer 4, 9's ball nearer 9: each goes in its own view and sees the other go in
  // its simulation of the other's view. Neither said anything yet.
  const Vec2 b4{0, -1.5}, b9{0, 1.5};
  int cases = 0;
  for (Task prev9 : {Task::NoOperation, Task::Go2Ball}) {
    auto t = silent_chasers();
    t[2].previous = prev9;  // both memories agree on last cycle's team assignment
    const auto d4 = silent_decide(4, t, m, b4, b9);
    const auto d9 = silent_decide(9, t, m, b9, b4);
    const bool h4 = is_ball_handling(d4.mine.task), h9 = is_ball_handling(d9.mine.task);
    EXPECT_NE(h4, h9);
    // Two newcomers: the lower number; 9 handled the ball last cycle: 9.
    EXPECT_EQ(h9, prev9 == Task::Go2Ball);
    EXPECT_EQ(d4.sim_yielded, !h4);
    EXPECT_EQ(d9.sim_yielded, !h9);
    ++cases;
  }
  // After silent_yield_max cycles of yielding without hearing 4's claim, 9 goes again (4 did not
  // go after all: its claim would have been heard).
  auto t = silent_chasers();
  const auto late = silent_decide(9, t, m, b9, b4, CoordParams{}.silent_yield_max);
  EXPECT_EQ(late.mine.task, Task::Go2Ball);
  EXPECT_FALSE(late.sim_yielded);
  std::printf("%d silent conflicts: exactly one newcomer goes in each; the yield ends after %d cycles\n",
              cases, CoordParams{}.silent_yield_max);
}

TEST(SilentNewcomers, AClaimHeardDecidesInsteadOfTheSimulation) {
  test::Env env;
  const auto m = env.model();
  // 9 said it goes: 4 yields to the claim (claim rule), and 9, hearing nothing from 4, keeps it
  // although 4 goes in 9's simulation and comes first by number.
  auto t = silent_chasers();
  t[2].claim = Claim{0, true, 4.0, std::nullopt};
  const auto d4 = silent_decide(4, t, m, {0, -1.5}, {0, 1.5});
  const auto d9 = silent_decide(9, t, m, {0, 1.5}, {0, -1.5});
  EXPECT_FALSE(is_ball_handling(d4.mine.task));
  EXPECT_FALSE(d4.sim_yielded);
  EXPECT_EQ(d9.mine.task, Task::Go2Ball);
}

TEST(RestartKicker, TheKickerOfOurRestartIsBarredFromTheBallUntilAnotherTouchesIt) {
  test::Env env;
  const auto m = env.model();
  // 9 took the kick-off as a dribble: the ball rolls ahead of it, 9 is nearest.
  std::vector<Mate> t{mate(1, {-49, 0}, 0, true), mate(7, {-6, 6}, 0.0), mate(9, {0.5, 0}, 0.0)};
  const Vec2 ball{2.5, 0}, vel{0.9, 0};
  auto free_view = view(7, t, ball, vel);
  EXPECT_EQ(test::entry(assign_team(free_view, m, test::formations(), CoordParams{}), 9).task, Task::Go2Ball);
  t[2].restart = RestartKick::Done;
  const auto a = assign_team(view(7, t, ball, vel), m, test::formations(), CoordParams{});
  EXPECT_FALSE(is_ball_handling(test::entry(a, 9).task));
  EXPECT_EQ(test::entry(a, 7).task, Task::Go2Ball);
  // The same in the kicker's own view.
  const auto a9 = assign_team(view(9, t, ball, vel), m, test::formations(), CoordParams{});
  EXPECT_FALSE(is_ball_handling(test::entry(a9, 9).task));
  EXPECT_EQ(test::entry(a9, 7).task, Task::Go2Ball);
  // The ball still at its foot (a compound kick): it may kick it again, not run after it.
  t[2].restart = RestartKick::Compound;
  const auto held = assign_team(view(9, t, {1.0, 0}), m, test::formations(), CoordParams{});
  EXPECT_TRUE(needs_ball(test::entry(held, 9).task)) << task_name(test::entry(held, 9).task);
  const auto away = assign_team(view(9, t, ball, vel), m, test::formations(), CoordParams{});
  EXPECT_FALSE(is_ball_handling(test::entry(away, 9).task));
  EXPECT_EQ(test::entry(away, 7).task, Task::Go2Ball);
  EXPECT_TRUE(our_restart(PlayMode::KickOffLeft, Side::Left));
  EXPECT_TRUE(our_restart(PlayMode::FreeKickRight, Side::Right));
  EXPECT_FALSE(our_restart(PlayMode::KickInRight, Side::Left));
  EXPECT_FALSE(our_restart(PlayMode::PlayOn, Side::Left));
  std::printf(
      "restart kicker: barred after its kick in the others' and its own view, free to kick a held ball\n");
}

}  // namespace
}  // namespace unison::coordination
