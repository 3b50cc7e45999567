#pragma once
// core/sim: the deterministic one-cycle physics of rcssserver 19 (player.cpp, leg.cpp,
// object.cpp, stadium.cpp), as pure functions over the plain structs of unison/model/state.hpp.
//
// Units and frame: rcssserver's global field frame (x towards the right goal, y down), metres,
// metres/cycle; command arguments in protocol units (power, degrees relative to body/neck).
//
// Noise is never drawn inside from a hidden source: every random quantity comes from the Rng&
// passed in. All noise in these functions is drawn so that ZeroNoiseRng (uniform -> midpoint)
// gives exactly the noiseless result:
//   * a symmetric factor (1 + u(-r, r)) becomes 1;
//   * rcssserver's polar noise fromPolar(drand(0, m), drand(-pi, pi)) is drawn as
//     fromPolar(|u(-m, m)|, u(-pi, pi)), which has the same distribution, and becomes 0;
//   * a Bernoulli draw with success probability p (tackle, catch) is u(0,1) < p, i.e. with
//     ZeroNoiseRng it succeeds iff p > 0.5 (rcssserver's "near certain" tackles succeed).
// With the server's noise parameters at 0 (the golden traces), any Rng gives the same result
// except for those Bernoulli draws.
//
// The order of a cycle is rcssserver's: commands take effect when they are parsed (turn, neck,
// kick, tackle, catch, move; a dash only records the legs), then Stadium::step applies the dash
// effects, moves every object (_inc, incl. goal posts), resolves collisions, and updates stamina.
// unison/sim/world.hpp has the whole-cycle entry points.

#include <cmath>
#include <numbers>
#include <optional>
#include <span>

#include "unison/base/rng.hpp"
#include "unison/model/commands.hpp"
#include "unison/model/params.hpp"
#include "unison/model/play_mode.hpp"
#include "unison/model/state.hpp"

namespace unison::sim {

// ---------------------------------------------------------------------------------------------
// Small numeric helpers with rcssserver's exact arithmetic (results are compared to the server's
// printed values cycle by cycle, so the formulas follow its operation order).

inline constexpr double kEps = 1.0e-10;          ///< rcssserver's EPS
inline constexpr double kPi = std::numbers::pi;  ///< std::numbers::pi, the one pi the project uses
inline constexpr double kDeg2Rad = kPi / 180.0;
inline constexpr double kRad2Deg = 180.0 / kPi;

/// rcssserver's normalize_angle: into [-pi, pi] (note: -pi stays -pi).
double normalize_angle_rad(double a);
/// sqrt(x*x + y*y), as PVector::r() (std::hypot may differ in the last bit).
inline double length(const Vec2& v) { return std::sqrt(v.x * v.x + v.y * v.y); }
/// atan2(y, x), 0 for the zero vector (PVector::th()).
inline double heading(const Vec2& v) { return (v.x == 0.0 && v.y == 0.0) ? 0.0 : std::atan2(v.y, v.x); }
inline Vec2 polar(double r, double th) { return {r * std::cos(th), r * std::sin(th)}; }
inline Vec2 rotate(const Vec2& v, double a) {
  const double c = std::cos(a), s = std::sin(a);
  return {v.x * c - v.y * s, v.x * s + v.y * c};
}
/// Polar noise of radius in [0, max_r) and uniform direction; zero with ZeroNoiseRng.
Vec2 polar_noise(double max_r, Rng& rng);

// ---------------------------------------------------------------------------------------------
// Object movement (MPObject::_inc).

/// The constants rcssserver gives a movable object (MPObject::setConstant).
struct MoveLimits {
  double size = 0.0;       ///< [m] radius (ball_size, or the type's player_size)
  double decay = 0.0;      ///< per-cycle velocity factor
  double rand = 0.0;       ///< movement noise factor (ball_rand / player_rand * prand_factor)
  double max_speed = 0.0;  ///< [m/cycle] applied only in a step with non-zero acceleration
  double max_accel = 0.0;  ///< [m/cycle^2]
};
MoveLimits ball_limits(const ServerParams& sp);
/// Player limits; `y_negative` applies slowness_on_top_for_<side> (rcssserver: pos.y < 0).
MoveLimits player_limits(const PlayerType& type, const ServerParams& sp, Side side, bool y_negative);

/// One move step (MPObject::_inc): cap accel, add to vel, cap speed (only if accel != 0), add
/// movement noise, resolve goal-post contact/crossing (elastic bounce off the 4 posts of radius
/// goal post 0.06 at (+-52.44, +-7.07)), move, decay vel, zero accel. Returns true if the object
/// touched a post. Wind is not modelled (every competition runs with wind_none).
bool move_object_step(Vec2& pos, Vec2& vel, Vec2& accel, const MoveLimits& lim, const ServerParams& sp,
                      Rng& rng);

/// Ball after one free step (no kick in this cycle beyond ball.accel), noise-free if rng is.
void move_ball(BallState& ball, const ServerParams& sp, Rng& rng);
/// Player after one move step (body and neck are not changed by movement).
void move_player(PlayerState& p, const PlayerType& type, const ServerParams& sp, Rng& rng);

// ---------------------------------------------------------------------------------------------
// Commands. Each returns whether it was taken (false: blocked because a main command was already
// taken this cycle, or the player is frozen by a tackle/foul).

/// Clamps to [min_dash_power, max_dash_power].
double normalize_dash_power(double power, const ServerParams& sp);
/// Clamps to [min_dash_angle, max_dash_angle] and rounds to dash_angle_step [deg].
double normalize_dash_dir(double dir_deg, const ServerParams& sp);
/// Share of the dash power that acts in direction dir [deg, relative to body]: 1 forward,
/// side_dash_rate at +-90, back_dash_rate at 180, linear in between.
double dash_dir_rate(double dir_deg, const ServerParams& sp);

/// (dash ...): records the leg commands (Player::dash / dashLeftLeg / dashRightLeg). The effect
/// is applied at the start of the step by apply_dash_effect. rcssserver quirk reproduced: the
/// bipedal form only checks the legs, not the main-command flag, so it also works after a kick
/// in the same cycle and during a tackle freeze.
bool apply_dash(PlayerState& p, const Dash& cmd, const ServerParams& sp);

/// Player::applyDashEffect: consumes stamina and pushes the dash acceleration; a one-legged or
/// uneven bipedal dash also turns the body. Called by the step. Returns whether a dash was set.
bool apply_dash_effect(PlayerState& p, const PlayerType& type, const ServerParams& sp, Rng& rng);

/// Body turn actually obtained from a turn moment [deg] at speed |vel| (no noise) [rad].
double turn_angle_rad(double moment_deg, double speed, const PlayerType& type, const ServerParams& sp);
/// (turn M): body += moment / (1 + inertia_moment * |vel|) (moment clamped to +-maxmoment).
bool apply_turn(PlayerState& p, const Turn& cmd, const PlayerType& type, const ServerParams& sp, Rng& rng);
/// (turn_neck M): neck = clamp(neck + clamp(M, neck moment range), neck angle range); once a cycle.
bool apply_turn_neck(PlayerState& p, const TurnNeck& cmd, const ServerParams& sp);

/// Whether rcssserver lets kicks (and tackles) move the ball in this play mode.
bool ball_kicks_allowed(PlayMode mode);
bool ball_kickable(const PlayerState& p, const BallState& ball, const PlayerType& type,
                   const ServerParams& sp);

struct KickResult {
  bool taken = false;                 ///< the command was accepted (a main command)
  bool kicked = false;                ///< the ball got an acceleration
  Vec2 accel{};                       ///< [m/cycle^2] pushed into the ball (before ball_accel_max capping)
  double effective_power_rate = 0.0;  ///< kick_power_rate * (1 - 0.25 dir/pi - 0.25 dist/margin)
};
/// Effective kick power rate for the ball at `ball_pos` relative to the player (Player::kick).
double kick_power_rate(const PlayerState& p, const Vec2& ball_pos, const PlayerType& type,
                       const ServerParams& sp);
/// (kick P D): pushes accel = P * rate in direction body + D into the ball, plus the v12 kick noise
/// of magnitude up to kick_rand * P/maxpower * (pos_rate + speed_rate). A failed kick (not
/// kickable or forbidden mode) still takes the command and sets the "k" marker.
KickResult apply_kick(PlayerState& p, BallState& ball, const Kick& cmd, const PlayerType& type,
                      const ServerParams& sp, PlayMode mode, Rng& rng);

/// Tackle failure probability (x/tackle_dist)^e + (|y|/tackle_width)^e with (x,y) the ball in the
/// body frame, e = tackle_exponent or foul_exponent; nullopt when the ball is behind and
/// tackle_back_dist is 0 (always a fault). Values >= 1 mean certain failure.
std::optional<double> tackle_fail_probability(const PlayerState& p, const Vec2& ball_pos,
                                              const ServerParams& sp, bool foul);
/// Ball acceleration of a successful v12+ tackle with argument `angle_deg` (noise-free).
Vec2 tackle_accel(const PlayerState& p, const Vec2& ball_pos, double angle_deg, const ServerParams& sp);

struct TackleResult {
  bool taken = false;
  bool success = false;      ///< the Bernoulli draw succeeded
  bool foul = false;         ///< the foul flag was set and an opponent could kick the ball
  bool ball_pushed = false;  ///< success in a mode where tackles move the ball
  double fail_probability = 1.0;
  Vec2 accel{};  ///< pushed into the ball
};
/// (tackle A [foul]) with the v12+ angle model. Freezes the player for tackle_cycles whatever the
/// outcome (0 after a successful foul tackle). `opponent_can_kick`: some enabled opponent has the
/// ball in its kickable area (needed for the foul flag).
TackleResult apply_tackle(PlayerState& p, BallState& ball, const Tackle& cmd, bool opponent_can_kick,
                          const PlayerType& type, const ServerParams& sp, PlayMode mode, Rng& rng);

/// Whether the goalie may try to catch (goalie, no ban, play_on or a penalty shoot-out mode).
bool catch_allowed(const PlayerState& p, PlayMode mode);
/// Probability that a catch towards dir succeeds with the ball at ball_pos (0 outside the area).
double catch_probability(const PlayerState& p, const Vec2& ball_pos, double dir_deg, const PlayerType& type,
                         const ServerParams& sp);

struct CatchResult {
  bool taken = false;
  bool attempted = false;  ///< passed the goalie/ban/play-mode checks (starts the catch ban)
  bool in_area = false;    ///< the ball was in the (stretched) catchable area
  bool caught = false;     ///< success: the goalie was moved next to the ball
  bool punched = false;    ///< probabilistic failure: the ball velocity is mirrored
};
/// (catch D). On success the goalie moves so that the ball is at ball_size + player_size in front
/// of it and turns to it; the ball itself is not moved nor stopped (holding it is the referee's
/// business, see WorldState::ball_catcher). The caller must resolve collisions afterwards
/// (rcssserver Stadium::ballCaught calls collisions()).
CatchResult apply_catch(PlayerState& p, BallState& ball, const Catch& cmd, const PlayerType& type,
                        const ServerParams& sp, PlayMode mode, Rng& rng);

struct MoveResult {
  bool taken = false;
  bool moved = false;
  bool to_opponent_field = false;  ///< rcssserver's "(warning moving_to_opponent_field)"
  bool too_many_moves = false;     ///< rcssserver's "(error too_many_moves)" (count still +1)
};
/// (move X Y) in own-side coordinates: works before kick-off and after a goal, and for the goalie
/// holding the ball in a free kick (at most goalie_max_moves). Elsewhere it is ignored and does
/// NOT take the main command. The caller resolves collisions after a before-kick-off move.
MoveResult apply_move(PlayerState& p, const Move& cmd, const ServerParams& sp, PlayMode mode,
                      bool holds_ball);

// ---------------------------------------------------------------------------------------------
// Per-cycle bookkeeping and stamina.

/// Player::resetCommandFlags at the start of a step: counts down tackle/foul freezes, frees the
/// main command unless frozen, clears the turn_neck flag and the legs.
void reset_command_flags(PlayerState& p);

/// Player::updateStamina (v13+ capacity model): recovery and effort decay below their thresholds,
/// effort recovers above effort_inc_thr, stamina refills by recovery * stamina_inc_max, limited
/// by stamina_max and by the remaining capacity (which decreases by the refill).
void update_stamina(PlayerState& p, const PlayerType& type, const ServerParams& sp);
/// Coach (recover): full stamina, recovery 1, effort_max, capacity reset.
void recover_all(PlayerState& p, const PlayerType& type, const ServerParams& sp);

// ---------------------------------------------------------------------------------------------
// Collisions (Stadium::collisions).

/// Resolves ball-player and player-player overlaps (up to 10 passes, each object moved to the
/// mean of its separated positions) and multiplies the velocity of every object that collided by
/// -0.1. Outside play_on the ball stays put and only the player is pushed out. The goalie holding
/// the ball (holder) does not collide with it. `types` is indexed by PlayerState::type_id.
/// Returns whether anything collided.
bool resolve_collisions(std::span<PlayerState> players, BallState& ball, std::span<const PlayerType> types,
                        const ServerParams& sp, PlayMode mode, std::optional<std::size_t> holder, Rng& rng);

}  // namespace unison::sim
