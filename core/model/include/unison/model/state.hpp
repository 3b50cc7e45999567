#pragma once
// The physical state of the ball and of a player, as rcssserver keeps it between two cycles.
// Plain values: core/sim steps them, the server owns one set, an agent's world model holds its
// estimate of the same structs, and the mental simulation copies them freely.
//
// Frame and units everywhere: rcssserver's GLOBAL field frame (x towards the right goal, y down,
// the left team's view; right-side players are NOT mirrored here), metres, metres per cycle,
// metres per cycle^2; angles are `Angle` (global for the body, relative to the body for the
// neck); stamina in rcssserver stamina units.

#include <cstdint>

#include "unison/base/ids.hpp"
#include "unison/geom/angle.hpp"
#include "unison/geom/vec2.hpp"

namespace unison {

/// The ball (rcssserver Ball / MPObject): position, velocity and the acceleration pushed into it
/// by kicks/tackles/punches since the last step (consumed and zeroed by the next move step).
struct BallState {
  Vec2 pos{};    ///< [m] global
  Vec2 vel{};    ///< [m/cycle] global
  Vec2 accel{};  ///< [m/cycle^2] pending, applied (capped at ball_accel_max) by the next step
  friend bool operator==(const BallState&, const BallState&) = default;
};

/// What one leg was told to do this cycle (rcssserver Leg). A plain (dash P D) drives both legs;
/// the v19 bipedal (dash (l P D) (r P D)) drives them separately. Turn/move/tackle only mark
/// the legs busy, which blocks a later bipedal dash in the same cycle.
struct LegCommand {
  enum class Kind : std::uint8_t { None, Dash, Turn, Move, Tackle };
  Kind kind = Kind::None;
  double dash_power = 0.0;  ///< [power] already clamped to [min_dash_power, max_dash_power]
  double dash_dir = 0.0;    ///< [deg] relative to body, clamped and rounded to dash_angle_step
  friend bool operator==(const LegCommand&, const LegCommand&) = default;
};

/// rcssserver's per-player command counters (sense_body / fullstate "count").
struct CommandCounts {
  int kick = 0, dash = 0, turn = 0, catch_ = 0, move = 0, turn_neck = 0, tackle = 0;
  friend bool operator==(const CommandCounts&, const CommandCounts&) = default;
};

/// Outcomes of one cycle's commands (rcssserver's KICK, KICK_FAULT, TACKLE_FAULT, CATCH... bits).
struct CycleMarkers {
  bool kicked = false;         ///< a kick was taken (also a failed one: "k" in fullstate)
  bool kick_failed = false;    ///< ... but the ball was not kickable / kicks not allowed
  bool tackled = false;        ///< a tackle was taken
  bool tackle_failed = false;  ///< ... and failed (or was a fault)
  bool catch_attempted = false;
  bool catch_failed = false;
  friend bool operator==(const CycleMarkers&, const CycleMarkers&) = default;
};

/// One player (rcssserver Player's physical part).
struct PlayerState {
  PlayerId id{};
  bool goalie = false;
  bool enabled = true;
  int type_id = 0;  ///< heterogeneous player type; index into the PlayerType table

  Vec2 pos{};    ///< [m] global
  Vec2 vel{};    ///< [m/cycle] global
  Vec2 accel{};  ///< [m/cycle^2] pending (dash push), applied by the next step
  Angle body{};  ///< global body direction
  Angle neck{};  ///< relative to the body, within [minneckang, maxneckang]

  double stamina = 8000.0;     ///< stamina_max at start
  double effort = 1.0;         ///< type's effort_max at start
  double recovery = 1.0;       ///< recover_init at start
  double capacity = 130600.0;  ///< v13+ stamina capacity left (stamina_capacity at start)

  // Counters that span cycles.
  int tackle_cycles = 0;             ///< [cycles] frozen after a tackle (tackle_cycles), counts down per step
  int foul_cycles = 0;               ///< [cycles] frozen after being charged with a foul
  int catch_ban = 0;                 ///< [cycles] goalie may not catch while > 0 (catch_ban_cycle)
  int goalie_moves_since_catch = 0;  ///< moves used of goalie_max_moves since the last catch

  // Command bookkeeping of the current cycle (rcssserver M_command_done, M_turn_neck_done, legs).
  bool command_done = false;    ///< a main command (dash/turn/kick/tackle/catch/move) was taken
  bool turn_neck_done = false;  ///< a turn_neck was taken this cycle
  LegCommand left_leg{};
  LegCommand right_leg{};

  // What the commands of a cycle did: `commanded` is filled while commands arrive, the step
  // latches it into `last` (what fullstate/see_global show: "k" kicked, "t" tackle_cycles > 0).
  CycleMarkers commanded{};
  CycleMarkers last{};
  bool collided_ball = false;  ///< collisions of the last step
  bool collided_player = false;
  bool collided_post = false;

  CommandCounts counts{};

  friend bool operator==(const PlayerState&, const PlayerState&) = default;
};

}  // namespace unison
