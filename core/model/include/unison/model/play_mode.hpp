#pragma once
// Play modes with rcssserver's names and indices (src/types.h PLAYMODE_STRINGS); the index is
// what game logs store in (playmode ...) / (pm N).

#include <array>
#include <optional>
#include <string_view>

#include "unison/base/ids.hpp"

namespace unison {

enum class PlayMode : int {
  Null = 0,
  BeforeKickOff,
  TimeOver,
  PlayOn,
  KickOffLeft,
  KickOffRight,
  KickInLeft,
  KickInRight,
  FreeKickLeft,
  FreeKickRight,
  CornerKickLeft,
  CornerKickRight,
  GoalKickLeft,
  GoalKickRight,
  AfterGoalLeft,
  AfterGoalRight,
  DropBall,
  OffsideLeft,
  OffsideRight,
  PenaltyKickLeft,
  PenaltyKickRight,
  FirstHalfOver,
  Pause,
  Human,
  FoulChargeLeft,
  FoulChargeRight,
  FoulPushLeft,
  FoulPushRight,
  FoulMultipleAttackerLeft,
  FoulMultipleAttackerRight,
  FoulBallOutLeft,
  FoulBallOutRight,
  BackPassLeft,
  BackPassRight,
  FreeKickFaultLeft,
  FreeKickFaultRight,
  CatchFaultLeft,
  CatchFaultRight,
  IndFreeKickLeft,
  IndFreeKickRight,
  PenaltySetupLeft,
  PenaltySetupRight,
  PenaltyReadyLeft,
  PenaltyReadyRight,
  PenaltyTakenLeft,
  PenaltyTakenRight,
  PenaltyMissLeft,
  PenaltyMissRight,
  PenaltyScoreLeft,
  PenaltyScoreRight,
  IllegalDefenseLeft,
  IllegalDefenseRight,
  MAX
};

inline constexpr std::array<std::string_view, static_cast<int>(PlayMode::MAX)> kPlayModeNames = {
    "",
    "before_kick_off",
    "time_over",
    "play_on",
    "kick_off_l",
    "kick_off_r",
    "kick_in_l",
    "kick_in_r",
    "free_kick_l",
    "free_kick_r",
    "corner_kick_l",
    "corner_kick_r",
    "goal_kick_l",
    "goal_kick_r",
    "goal_l",
    "goal_r",
    "drop_ball",
    "offside_l",
    "offside_r",
    "penalty_kick_l",
    "penalty_kick_r",
    "first_half_over",
    "pause",
    "human_judge",
    "foul_charge_l",
    "foul_charge_r",
    "foul_push_l",
    "foul_push_r",
    "foul_multiple_attack_l",
    "foul_multiple_attack_r",
    "foul_ballout_l",
    "foul_ballout_r",
    "back_pass_l",
    "back_pass_r",
    "free_kick_fault_l",
    "free_kick_fault_r",
    "catch_fault_l",
    "catch_fault_r",
    "indirect_free_kick_l",
    "indirect_free_kick_r",
    "penalty_setup_l",
    "penalty_setup_r",
    "penalty_ready_l",
    "penalty_ready_r",
    "penalty_taken_l",
    "penalty_taken_r",
    "penalty_miss_l",
    "penalty_miss_r",
    "penalty_score_l",
    "penalty_score_r",
    "illegal_defense_l",
    "illegal_defense_r",
};

constexpr std::string_view to_string(PlayMode m) { return kPlayModeNames[static_cast<int>(m)]; }
constexpr std::optional<PlayMode> play_mode_from_string(std::string_view s) {
  for (int i = 1; i < static_cast<int>(PlayMode::MAX); ++i)
    if (kPlayModeNames[i] == s) return static_cast<PlayMode>(i);
  return std::nullopt;
}
constexpr std::optional<PlayMode> play_mode_from_index(int i) {
  if (i < 0 || i >= static_cast<int>(PlayMode::MAX)) return std::nullopt;
  return static_cast<PlayMode>(i);
}
/// rcssserver's stoppage modes (referee holds play, the clock stops, nobody may kick): after a
/// goal, offside, illegal defense, fouls, back pass, free kick fault and catch fault.
constexpr bool is_stoppage(PlayMode m) {
  switch (m) {
    case PlayMode::AfterGoalLeft:
    case PlayMode::AfterGoalRight:
    case PlayMode::OffsideLeft:
    case PlayMode::OffsideRight:
    case PlayMode::IllegalDefenseLeft:
    case PlayMode::IllegalDefenseRight:
    case PlayMode::FoulChargeLeft:
    case PlayMode::FoulChargeRight:
    case PlayMode::FoulPushLeft:
    case PlayMode::FoulPushRight:
    case PlayMode::BackPassLeft:
    case PlayMode::BackPassRight:
    case PlayMode::FreeKickFaultLeft:
    case PlayMode::FreeKickFaultRight:
    case PlayMode::CatchFaultLeft:
    case PlayMode::CatchFaultRight: return true;
    default: return false;
  }
}

/// Set plays a side takes by kicking the ball: kick-off, kick-in, free kick, corner kick, goal kick
/// and indirect free kick (rcssserver's FreeKickRef handles these).
constexpr bool is_set_play(PlayMode m) {
  switch (m) {
    case PlayMode::KickOffLeft:
    case PlayMode::KickOffRight:
    case PlayMode::KickInLeft:
    case PlayMode::KickInRight:
    case PlayMode::FreeKickLeft:
    case PlayMode::FreeKickRight:
    case PlayMode::CornerKickLeft:
    case PlayMode::CornerKickRight:
    case PlayMode::GoalKickLeft:
    case PlayMode::GoalKickRight:
    case PlayMode::IndFreeKickLeft:
    case PlayMode::IndFreeKickRight: return true;
    default: return false;
  }
}

/// The _l/_r pair's member for the given side (e.g. kick_off_l for Left), from the left one.
constexpr PlayMode sided(PlayMode left_mode, Side s) {
  return s == Side::Right ? static_cast<PlayMode>(static_cast<int>(left_mode) + 1) : left_mode;
}

}  // namespace unison
