// The cost model: P with eq. 8 detours, the intercept search and its lower bounds.
#include <gtest/gtest.h>

#include "helpers.hpp"
#include "unison/coordination/cost_model.hpp"

namespace unison::coordination {
namespace {

using test::mate;

class CostModelTest : public ::testing::Test {
 protected:
  test::Env env;
  CoordParams p;
};

TEST_F(CostModelTest, Eq8DetourAroundAnAssignedTarget) {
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

TEST_F(CostModelTest, InterceptSearchMatchesTheProjector) {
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

TEST_F(CostModelTest, LowerBoundsStayBelowTheProjectorsCycles) {
  const auto m = env.model();
  const Mate r = mate(5, {0.0, 0.0}, 0.0);
  const double speed = m.type_of(r).player_speed_max;
  // A ball at the feet: no cycle at all (the kickable area's cycle granted).
  EXPECT_DOUBLE_EQ(m.intercept_lower_bound(r, BallState{{0.3, 0.0}, {}, {}}, 60), -m.params().kick_bonus);
  // A still ball 20 m away: at least the walk at top speed, less the stop tolerance.
  const BallState far{{20.0, 0.0}, {}, {}};
  const double lb = m.intercept_lower_bound(r, far, 60);
  EXPECT_GE(lb, (20.0 - m.params().stop_tolerance) / speed - m.params().kick_bonus - 1.0);
  EXPECT_DOUBLE_EQ(m.move_lower_bound(r, far.pos), (20.0 - m.params().stop_tolerance) / speed);
  // The projector's intercept and walk respect the bounds up to bound_margin.
  const auto ic = m.intercept(r, far, 60);
  ASSERT_TRUE(ic);
  EXPECT_GE(ic->cycles, lb - m.params().bound_margin);
  EXPECT_GE(m.cycles(r, predictor::TargetState{far.pos, Angle{}, 0.0}),
            m.move_lower_bound(r, far.pos) - m.params().bound_margin);
}

}  // namespace
}  // namespace unison::coordination
