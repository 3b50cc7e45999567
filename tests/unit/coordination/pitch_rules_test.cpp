// The shared pitch rules: who takes a restart, and which opponents block a pass lane.
#include "unison/coordination/pitch_rules.hpp"

#include <gtest/gtest.h>

#include "unison/model/pitch.hpp"

namespace unison::coordination {
namespace {

TEST(PitchRules, GoalieTakesGoalKicksAndFreeKicksNearItsGoalLine) {
  EXPECT_TRUE(goalie_restart(PlayMode::GoalKickLeft, Side::Left, {-47.0, 9.16}));
  EXPECT_TRUE(goalie_restart(PlayMode::GoalKickRight, Side::Right, {47.0, -9.16}));
  EXPECT_FALSE(goalie_restart(PlayMode::GoalKickRight, Side::Left, {47.0, -9.16}));
  // A free kick in the own penalty area within 6 m of the goal line: after a catch.
  EXPECT_TRUE(goalie_restart(PlayMode::FreeKickLeft, Side::Left, {-50.0, 3.0}));
  EXPECT_FALSE(goalie_restart(PlayMode::FreeKickLeft, Side::Left, {-45.0, 3.0}));   // 7.5 m out
  EXPECT_FALSE(goalie_restart(PlayMode::FreeKickLeft, Side::Left, {-50.0, 25.0}));  // outside the area
  EXPECT_TRUE(goalie_restart(PlayMode::FreeKickRight, Side::Right, {50.0, -3.0}));
  EXPECT_FALSE(goalie_restart(PlayMode::KickInLeft, Side::Left, {-50.0, 3.0}));
}

TEST(PitchRules, PassLaneWidensAlongTheLineAndEndsBeyondTheReceiver) {
  const PassLane lane({0.0, 0.0}, {20.0, 0.0}, LaneShape{1.0, 0.1, 2.0});
  EXPECT_DOUBLE_EQ(lane.length(), 20.0);
  EXPECT_TRUE(lane.blocked_by({1.0, 0.5}));    // 0.5 < 1.0 + 0.1
  EXPECT_FALSE(lane.blocked_by({1.0, 1.5}));   // 1.5 > 1.1
  EXPECT_TRUE(lane.blocked_by({10.0, 1.5}));   // 1.5 < 2.0
  EXPECT_TRUE(lane.blocked_by({21.5, -0.5}));  // past the receiver, within `beyond`
  EXPECT_FALSE(lane.blocked_by({22.5, 0.0}));  // farther beyond
  EXPECT_FALSE(lane.blocked_by({-0.5, 0.0}));  // behind the passer
  // Any direction: the same lane turned.
  const PassLane diag({5.0, 5.0}, {-5.0, -5.0}, LaneShape{1.0, 0.0, 0.0});
  EXPECT_TRUE(diag.blocked_by({0.5, -0.5}));
  EXPECT_FALSE(diag.blocked_by({1.0, -1.0}));
}

TEST(PitchRules, ClampToFieldKeepsAMarginOrAnOverhang) {
  EXPECT_EQ(clamp_to_field({60.0, -40.0}), (Vec2{Pitch::kHalfLength, -Pitch::kHalfWidth}));
  EXPECT_EQ(clamp_to_field({60.0, 10.0}, 2.0), (Vec2{Pitch::kHalfLength - 2.0, 10.0}));
  EXPECT_EQ(clamp_to_field({-60.0, 40.0}, -3.0), (Vec2{-Pitch::kHalfLength - 3.0, Pitch::kHalfWidth + 3.0}));
}

}  // namespace
}  // namespace unison::coordination
