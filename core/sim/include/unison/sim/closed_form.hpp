#pragma once
// Closed forms of the noise-free rcssserver movement, for the agents (interception, passing,
// reachability). They agree with stepping core/sim without noise (tests check it).
//
// A freely rolling ball with velocity v (after the kick's acceleration has been applied) moves
// v, v*d, v*d^2, ... (d = ball_decay): after n cycles it has travelled |v| (1 - d^n) / (1 - d),
// and at most |v| / (1 - d).

#include <optional>

#include "unison/model/params.hpp"
#include "unison/model/state.hpp"

namespace unison::sim {

/// Ball position after n free cycles [m, global] (ball.accel is ignored: call after a kick step,
/// or add the capped acceleration to vel first).
Vec2 ball_position_after(const BallState& ball, int n, double ball_decay);
/// Ball velocity after n free cycles [m/cycle].
Vec2 ball_velocity_after(const BallState& ball, int n, double ball_decay);
/// Distance [m] a ball with initial speed travels in n cycles.
double ball_travel_distance(double speed, int n, double ball_decay);
/// Distance [m] the ball travels before it stops (n -> infinity).
double ball_final_distance(double speed, double ball_decay);
/// Fewest cycles for the ball to travel `distance` [m]; nullopt if it never gets there.
std::optional<int> cycles_for_ball_to_travel(double speed, double distance, double ball_decay);
/// Initial speed [m/cycle] needed to travel `distance` in n cycles (may exceed ball_speed_max).
double ball_speed_for_distance(double distance, int n, double ball_decay);

/// Distance [m] a player of this type covers in n cycles dashing straight at `power` (forward,
/// constant effort), starting with speed v0 along the dash direction; speed capped at the type's
/// player_speed_max and the acceleration at player_accel_max, as the step does.
double player_dash_distance(const PlayerType& type, const ServerParams& sp, int n, double v0 = 0.0,
                            double power = 100.0, double effort = 1.0);
/// Fewest cycles for such a player to cover `distance` [m] (nullopt beyond max_cycles).
std::optional<int> cycles_for_player_to_reach(const PlayerType& type, const ServerParams& sp, double distance,
                                              double v0 = 0.0, int max_cycles = 200, double power = 100.0,
                                              double effort = 1.0);

}  // namespace unison::sim
