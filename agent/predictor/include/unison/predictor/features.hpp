#pragma once
// The ONE feature definition of the neural projector P (STYLE rule 2): the learning code that
// makes P's training patterns and the agent's Projector both call projector_features(), and
// the weight file records kProjectorFeatureSet, which the Projector checks on load.
//
// A pattern maps a start state ζs = <position, velocity, body angle> and a target state
// ζt = <position, orientation, velocity> to the cycles needed (paper section 3.2, eq. 7).
// The features are expressed in the START's egocentric frame (origin at the start position,
// x axis along the start body direction), so P is invariant to where on the field the move
// happens and to the field's orientation.
//
// Type dependence: lengths [m] and speeds [m/cycle] are divided by the player type's top speed
// real_speed_max(max_dash_power) [m/cycle] ("cycles at top speed"). For type 0 with rcssserver's
// default parameters that speed is exactly 1.0, so the features are the raw values; for a
// heterogeneous type they give a first-order rescaling (P was trained on type 0 only: turn
// dynamics of other types, e.g. their inertia_moment, are not represented).

#include <array>
#include <string_view>

#include "unison/geom/angle.hpp"
#include "unison/geom/vec2.hpp"
#include "unison/model/params.hpp"
#include "unison/model/state.hpp"

namespace unison::predictor {

/// The kinematic part of a player's state that P reads (global frame, m, m/cycle).
struct MotionState {
  Vec2 pos{};    ///< [m] global
  Vec2 vel{};    ///< [m/cycle] global, as rcssserver keeps it (after the cycle's decay)
  Angle body{};  ///< global body direction

  static MotionState of(const PlayerState& p) { return {p.pos, p.vel, p.body}; }
};

/// A target state ζt: where to be, facing where, and how fast along that facing.
struct TargetState {
  Vec2 pos{};          ///< [m] global
  Angle body{};        ///< global body direction wanted on arrival
  double speed = 0.0;  ///< [m/cycle] velocity wanted on arrival, along `body` (0 = stand)

  /// The target seen as a start state (eq. 8 chains P through intermediate states).
  [[nodiscard]] MotionState as_start() const { return {pos, Vec2::polar(speed, body), body}; }
};

/// [m] The training draws targets up to this far from the start (the default of
/// learning's ProjectorEpisodeConfig::max_target_distance; the shipped weights were made so).
inline constexpr double kProjectorTrainingDistance = 40.0;
/// [cycles at top speed] How far a target may lie for P itself to predict the time to it: 5 short
/// of the training's edge for the default type (top speed 1 m/cycle), where the patterns thin out
/// and P bends (a turned start: +3 cycles from 38 to 40 m). Projector::cycles_to_reach runs the
/// rest of a farther way at top speed.
inline constexpr double kProjectorReliableRun = kProjectorTrainingDistance - 5.0;

/// The type's top speed [m/cycle], the unit of P's lengths (guarded: a degenerate type cannot make
/// it zero).
[[nodiscard]] double projector_top_speed(const PlayerType& type, const ServerParams& sp);

/// Version of the feature definition below; bump it whenever projector_features() changes.
inline constexpr std::string_view kProjectorFeatureSet = "proj-v1";
inline constexpr int kProjectorNumFeatures = 11;
using ProjectorFeatures = std::array<double, kProjectorNumFeatures>;

/// P's input features (frame: start egocentric; lengths and speeds in units of the type's top
/// speed, i.e. [cycles at top speed] and [share of top speed]):
///   0  d           distance start -> target
///   1  cos a       a = direction to the target relative to the start body
///   2  sin a
///   3  cos o       o = target orientation relative to the start body
///   4  sin o
///   5  v_x         start velocity along the start body
///   6  v_y         start velocity across the start body
///   7  s           target speed
///   8  cos b       b = target orientation relative to the direction start -> target
///   9  sin b           (for d < 1 cm: b = o)
///  10  d_drift     distance from where the start drifts to in one cycle (pos + vel) to the target
/// Pure; no allocation.
[[nodiscard]] ProjectorFeatures projector_features(const MotionState& start, const TargetState& target,
                                                   const PlayerType& type, const ServerParams& sp);

}  // namespace unison::predictor
