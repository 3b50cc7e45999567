// Task names and classes.
#include <gtest/gtest.h>

#include "unison/coordination/task.hpp"

namespace unison::coordination {
namespace {

TEST(TaskTest, NamesRoundTripAndBallHandling) {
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

}  // namespace
}  // namespace unison::coordination
