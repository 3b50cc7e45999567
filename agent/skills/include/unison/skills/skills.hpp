#pragma once
// Low-level skills: pure functions from a player's state (and the ball's) to the command to send
// this cycle. Every prediction inside is core/sim (the one physics): a skill that says "the ball
// will be kickable in 7 cycles" means that stepping core/sim without noise with the commands
// this skill returns takes 7 cycles.
//
// Frame and units: rcssserver's global frame (state.hpp), metres, metres/cycle; command
// arguments in protocol units (power, degrees relative to the body / neck).

#include <optional>
#include <span>
#include <vector>

#include "unison/model/commands.hpp"
#include "unison/model/params.hpp"
#include "unison/model/play_mode.hpp"
#include "unison/model/state.hpp"
#include "unison/sim/world.hpp"

namespace unison::skills {

/// What the skills need to know of the world; `self.type_id` indexes prm.types.
struct SkillContext {
  sim::SimParams prm;
  PlayerState self{};
  BallState ball{};
  PlayMode mode = PlayMode::PlayOn;
  [[nodiscard]] const PlayerType& type() const { return prm.type_of(self); }
  [[nodiscard]] const ServerParams& sp() const { return prm.server; }
};

/// Tunables of the skills (each a named threshold with its unit).
struct SkillParams {
  double turn_min_angle = 12.0;   ///< [deg] go_to_point dashes without turning below this error
  int intercept_max_cycles = 60;  ///< [cycles] search horizon of plan_intercept
  double intercept_tolerance =
      0.6;                      ///< [share of kickable area] how close to the ball point go_to_point aims
  double hold_radius = 0.6;     ///< [share of kickable area] where hold_ball keeps the ball
  double dribble_speed = 0.75;  ///< [m/cycle] ball speed of a dribble kick
  double pass_end_speed = 1.2;  ///< [m/cycle] ball speed wanted when it reaches the receiver
  double min_tackle_probability = 0.8;  ///< tackle only when it succeeds at least this often
  double min_catch_probability = 0.9;
};

// ------------------------------------------------------------------------------ moving

/// The turn that points the body at `target` (moment compensated for inertia, clamped).
Turn turn_to_point(const SkillContext& c, const Vec2& target);
/// The turn that sets the body to `dir` (global).
Turn turn_to_dir(const SkillContext& c, Angle dir);
/// Turn or dash towards `target`; nullopt when already within `tolerance` [m] of it (after the
/// drift of this cycle). The dash power is cut so that the player does not overshoot.
std::optional<BodyCommand> go_to_point(const SkillContext& c, const Vec2& target, double tolerance,
                                       double max_power = 100.0, const SkillParams& sk = {});
/// go_to_point, then turn to `body` once there; nullopt when position and body are both reached.
std::optional<BodyCommand> go_to_pose(const SkillContext& c, const Vec2& target, Angle body, double tolerance,
                                      double angle_tolerance_deg = 10.0, double max_power = 100.0,
                                      const SkillParams& sk = {});

/// One noise-free cycle of `self` (and the ball) with `cmd`, by core/sim.
void simulate_cycle(SkillContext& c, const std::optional<BodyCommand>& cmd);

// --------------------------------------------------------------------------- intercept

struct InterceptPlan {
  int cycles = 0;                      ///< cycles until the ball is kickable (0 = kickable now)
  Vec2 point{};                        ///< [m] where the ball is then
  Vec2 target{};                       ///< [m] the ball point go_to_point aims at
  std::optional<BodyCommand> first{};  ///< the command to send now (nullopt when kickable now)
};
/// Fewest cycles to get the ball into the kickable area by go_to_point steps, found by stepping
/// core/sim; nullopt when not within sk.intercept_max_cycles.
std::optional<InterceptPlan> plan_intercept(const SkillContext& c, const SkillParams& sk = {});

/// Cycles a player of type `type` at `pos` with velocity `vel` needs to reach a ball that
/// follows the free-ball model (no turn model: a lower bound used for teammates/opponents).
std::optional<int> estimate_reach_cycles(const PlayerType& type, const ServerParams& sp, const Vec2& pos,
                                         const BallState& ball, int max_cycles = 60,
                                         double extra_cycles = 1.0);

// -------------------------------------------------------------------------------- kicks

struct KickPlan {
  Kick first{};                ///< the kick to send now
  int kicks = 1;               ///< kicks the plan needs (1 or 2)
  double speed = 0.0;          ///< [m/cycle] ball speed the plan reaches towards the target
  bool reaches_speed = false;  ///< speed is the asked one (else the best that can be done)
};
/// Kick the ball towards `target` with initial speed `speed` [m/cycle] (capped at ball_speed_max):
/// one kick when the kick power allows, else a first kick that puts the ball where a second one
/// can; falls back to the fastest single kick in the right direction. nullopt when not kickable.
std::optional<KickPlan> kick_to(const SkillContext& c, const Vec2& target, double speed);
/// The fastest speed [m/cycle] one kick can give the ball towards `dir` now (0 if not kickable).
double max_kick_speed(const SkillContext& c, Angle dir);
/// A kick that leaves the ball where it stays kickable next cycle, away from `threat` (an
/// opponent's position, if any).
std::optional<Kick> hold_ball(const SkillContext& c, std::optional<Vec2> threat, const SkillParams& sk = {});
/// A kick that stops the ball (kills its velocity) if possible.
std::optional<Kick> stop_ball(const SkillContext& c);

/// Dribble towards `target`: kicks the ball ahead at sk.dribble_speed when kickable, else
/// intercepts it.
std::optional<BodyCommand> dribble(const SkillContext& c, const Vec2& target, const SkillParams& sk = {});
/// Initial speed [m/cycle] for a pass of `distance` that arrives with sk.pass_end_speed.
double pass_speed(double distance, const ServerParams& sp, const SkillParams& sk = {});
/// Pass to `receiver`: kick_to with pass_speed().
std::optional<KickPlan> pass(const SkillContext& c, const Vec2& receiver, const SkillParams& sk = {});
/// The point on the goal line of the goal that `attack` attacks (Left team attacks x = +52.5)
/// farthest from the goalie, inside the posts by 1 m.
Vec2 shoot_target(const ServerParams& sp, Side attack, std::optional<Vec2> goalie);
std::optional<KickPlan> shoot(const SkillContext& c, Side attack, std::optional<Vec2> goalie);
/// Kick the ball away, fast, towards the opponent half and the nearest touch line.
std::optional<KickPlan> clear_ball(const SkillContext& c, Side attack);

/// A tackle pushing the ball towards `target` when its success probability reaches
/// sk.min_tackle_probability (nullopt otherwise).
std::optional<Tackle> tackle(const SkillContext& c, const Vec2& target, const SkillParams& sk = {});

// ------------------------------------------------------------------------------- goalie

/// A catch when allowed and likely (sk.min_catch_probability).
std::optional<Catch> goalie_catch(const SkillContext& c, const SkillParams& sk = {});
/// Where the goalie of `own` side stands for the ball at `ball`: on the line from the goal centre
/// to the ball, further out when the ball is closer, inside the goal area.
Vec2 goalie_position(const Vec2& ball, Side own);

// ---------------------------------------------------------------------------- neck/view

/// The body direction after `cmd` (turns change it this cycle).
Angle body_after(const SkillContext& c, const std::optional<BodyCommand>& cmd);
/// Turn the neck so that the head points at `point`, given the body direction after this
/// cycle's body command (clamped to the neck range).
TurnNeck neck_to_point(const SkillContext& c, Angle body_next, const Vec2& point);
/// Sweep the neck left-right over the neck range (period 4 cycles at wide view).
TurnNeck neck_scan(const SkillContext& c, Angle body_next, Cycle time);
/// Narrow (a see every cycle in synch_see) when the ball is close and known, or when a kick can
/// change its course next step (`kick_soon`) and it is within kWatchKickDist; wide when it is
/// lost, else normal (a see every second cycle).
ViewWidth choose_view_width(std::optional<double> ball_dist, int ball_age, bool kick_soon = false);
/// [m] Up to this distance a ball about to be kicked is watched with the narrow view: a kick
/// between two sees of the normal view is the largest part of the ball estimate's error.
inline constexpr double kWatchKickDist = 40.0;

}  // namespace unison::skills
