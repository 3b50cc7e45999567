#pragma once
// The go-to-state driver whose cycle counts the projector P learns (paper fig. 2: "a robot is
// set to a randomly defined start state and has to drive to a randomly defined target state").
// Built on the agent's skills (go_to_pose / go_to_point / turn_to_dir), so P predicts what the
// agent's own movement does:
//   * a standing target (speed < DriveParams::moving_speed) is exactly skills::go_to_pose, and it
//     is reached when go_to_pose has nothing left to do;
//   * a moving target (arrive at `pos` facing `body` with speed `speed` along it) is driven by a
//     run-in: go (go_to_point) to the run-in point behind the target on its line, turn to the
//     target orientation, then dash at full power through the target, steering with the dash
//     direction at a point beyond it on its line while inside the run-in corridor.
//
// Frame and units: rcssserver's global frame, m, m/cycle; velocities as rcssserver keeps them
// (after the cycle's decay, what sense_body reports), so for type 0 the largest speed a running
// player holds is about 0.4 m/cycle (it moves 1 m per cycle).

#include <optional>

#include "unison/model/commands.hpp"
#include "unison/predictor/features.hpp"
#include "unison/skills/skills.hpp"

namespace unison::predictor {

struct DriveParams {
  double pos_tolerance = 0.5;         ///< [m] distance at which the target position counts as reached
  double angle_tolerance_deg = 10.0;  ///< [deg] body error at which the orientation counts as reached
  double speed_tolerance = 0.05;      ///< [m/cycle] a moving target is reached at speed >= speed - this
  double moving_speed = 0.05;         ///< [m/cycle] targets slower than this are standing targets
  double run_in_margin = 1.0;         ///< [m] added to the acceleration distance of the run-in
  double run_in_cone = 0.15;          ///< [m/m] run-in corridor: lateral error <= this x distance behind
  double run_in_aim_beyond = 3.0;     ///< [m] on the run-in, steer at this point beyond the target
  double run_in_max_dash_dir = 45.0;  ///< [deg] on the run-in, largest dash direction used for steering
};

/// Whether `self` is in the target state (see the file comment for the two kinds of target).
/// For a moving target the position tolerance grows to 0.6 x the distance covered per cycle,
/// so that a full-speed run cannot step over the tolerance circle.
[[nodiscard]] bool state_reached(const skills::SkillContext& c, const TargetState& t,
                                 const DriveParams& p = {});

/// [m] distance a player of type `type` at rest covers with full-power dashes until its speed
/// reaches `speed` [m/cycle] (noise-free, full effort), plus p.run_in_margin.
[[nodiscard]] double run_in_distance(const PlayerType& type, const ServerParams& sp, double speed,
                                     const DriveParams& p = {});

/// The command that drives towards t this cycle; nullopt when state_reached().
[[nodiscard]] std::optional<BodyCommand> drive_to_state(const skills::SkillContext& c, const TargetState& t,
                                                        const DriveParams& p = {});

}  // namespace unison::predictor
