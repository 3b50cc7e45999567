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
  int situations = 0, compared = 0;
  for (int trial = 0; trial < 40; ++trial) {
    const auto t = random_team(rng);
    std::vector<Vec2> opps;
    for (int i = 0; i < 8; ++i) opps.push_back({x(rng), y(rng)});
    Vec2 ball{x(rng), y(rng)};
    if (trial % 3 == 0) ball = t[static_cast<std::size_t>(2 + trial % 9)].state.pos + Vec2{0.3, 0.0};  // someone holds it
    const Vec2 bv = trial % 3 == 0 ? Vec2{} : Vec2{v(rng), v(rng)};
    std::optional<TeamAssignment> first;
    std::optional<std::vector<Entry>> first_team;
    for (Unum agent = 1; agent <= 11; ++agent) {
      const auto own = view(agent, t, ball, bv, opps);
      std::vector<TeamView> mates;
      for (const auto& m : own.mates)
        if (m.unum != agent) mates.push_back(view(m.unum, t, ball, bv, opps));
      const auto m = env.model();  // each agent its own cost model (cache)
      const auto a = assign_team(own, m, test::formations(), p);
      const auto d = simulate_team(own, mates, m, test::formations(), p, /*always_recompute=*/true);
      if (!first) {
        first = a;
        first_team = d.team;
        EXPECT_LE(a.ball_handlers().size(), 1u) << "trial " << trial;
        if (a.ball_handlers().size() > 1)
          for (const auto& e : a.entries)
            std::printf("  %d %s cost %.2f pos %.1f %.1f ball %.1f %.1f\n", e.unum, std::string(task_name(e.task)).c_str(),
                        e.cost.value_or(-1), own.mate(e.unum)->state.pos.x, own.mate(e.unum)->state.pos.y, ball.x, ball.y);
        continue;
      }
      ASSERT_EQ(a.entries.size(), first->entries.size());
      for (std::size_t i = 0; i < a.entries.size(); ++i) {
        EXPECT_EQ(a.entries[i].task, first->entries[i].task) << "trial " << trial << " agent " << agent;
        EXPECT_EQ(a.entries[i].partner, first->entries[i].partner);
        EXPECT_EQ(a.entries[i].cost, first->entries[i].cost);
        EXPECT_EQ(d.team[i].task, (*first_team)[i].task);
        ++compared;
      }
      EXPECT_FALSE(d.yielded);
    }
    ++situations;
  }
  std::printf("%d situations x 11 agents: %d team entries compared, all equal\n", situations, compared);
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
