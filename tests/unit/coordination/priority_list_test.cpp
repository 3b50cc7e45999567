// The priority lists and their target points.
#include <gtest/gtest.h>

#include "helpers.hpp"
#include "unison/coordination/priority_list.hpp"
#include "unison/coordination/situation.hpp"

namespace unison::coordination {
namespace {

using namespace test;  // helpers.hpp: team, mate, view, entry, ball_handlers

class PriorityList : public ::testing::Test {
 protected:
  test::Env env;
  CoordParams p;
};

TEST_F(PriorityList, DefensePriorityList) {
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

}  // namespace
}  // namespace unison::coordination
