#pragma once
// The learned dynamics Δ (paper eq. 6): ζ_succ = Δ(ζ_c, ξ), an MLP (trained with iRprop+ by
// `unison-train dynamics`, weights in learning/models/dynamics.nn) mapping a player's current
// motion state and the body command sent to its state one cycle later, learned from core/sim
// transitions with the server's noise. The agent uses it across the dead time between sensing
// and acting and to detect a stuck robot (predicted vs observed motion); core/sim remains the
// exact physics, Δ is the paper's learned model of it.
//
// One feature definition (STYLE rule 2): dynamics_features() is used by the generator and by
// Dynamics, and the weight file records kDynamicsFeatureSet. Frame: the current body frame
// (x along the body), units of the type's top speed as in features.hpp.

#include <array>
#include <optional>
#include <string>
#include <string_view>

#include "unison/base/expected.hpp"
#include "unison/model/commands.hpp"
#include "unison/model/params.hpp"
#include "unison/nn/float_mlp.hpp"
#include "unison/nn/model.hpp"
#include "unison/predictor/features.hpp"

namespace unison::predictor {

inline constexpr std::string_view kDynamicsKind = "dynamics";
inline constexpr std::string_view kDynamicsFeatureSet = "dyn-v1";
inline constexpr int kDynamicsNumFeatures = 10;
inline constexpr int kDynamicsNumOutputs = 5;
using DynamicsFeatures = std::array<double, kDynamicsNumFeatures>;
using DynamicsOutputs = std::array<double, kDynamicsNumOutputs>;

/// Δ's inputs (current body frame, speeds in units of the type's top speed):
///   0 v_x, 1 v_y       velocity along / across the body
///   2 effort           current effort (scales the dash)
///   3 is_dash          1 for a (dash P D), else 0
///   4 power            dash power / max_dash_power (0 unless a dash)
///   5 cos D, 6 sin D   dash direction relative to the body (1, 0 unless a dash)
///   7 is_turn          1 for a (turn M), else 0
///   8 moment           turn moment / maxmoment (0 unless a turn)
///   9 speed            |v|
/// Any other command (or none) counts as "no command". Bipedal dashes are not represented.
[[nodiscard]] DynamicsFeatures dynamics_features(const MotionState& s, double effort,
                                                 const std::optional<BodyCommand>& cmd,
                                                 const PlayerType& type, const ServerParams& sp);

/// Δ's outputs (CURRENT body frame): 0,1 displacement over the cycle [m]; 2,3 velocity after the
/// cycle [m/cycle]; 4 body turn [deg].
[[nodiscard]] DynamicsOutputs dynamics_targets(const MotionState& before, const MotionState& after);
/// Inverse of dynamics_targets: the state after, in the global frame.
[[nodiscard]] MotionState apply_dynamics_outputs(const MotionState& before, const DynamicsOutputs& out);

class Dynamics {
 public:
  /// Errors as Projector::from_model (kind "dynamics", feature set kDynamicsFeatureSet, 10 in, 5 out).
  static Expected<Dynamics> from_model(MlpModel model, const ServerParams& sp,
                                       const PlayerType& default_type);
  static Expected<Dynamics> load(const std::string& path, const ServerParams& sp,
                                 const PlayerType& default_type);

  /// The state one cycle after sending cmd (nullopt: no body command) in state s. No allocation.
  [[nodiscard]] MotionState predict(const MotionState& s, double effort,
                                    const std::optional<BodyCommand>& cmd, const PlayerType& type) const;
  [[nodiscard]] MotionState predict(const MotionState& s, double effort,
                                    const std::optional<BodyCommand>& cmd) const {
    return predict(s, effort, cmd, default_type_);
  }
  [[nodiscard]] const MlpModel& model() const { return model_; }

 private:
  Dynamics(MlpModel m, const ServerParams& sp, const PlayerType& t);
  MlpModel model_;
  ServerParams sp_;
  PlayerType default_type_;
  FloatMlp fast_;  // the network in float for inference (its buffers: one object per thread)
};

}  // namespace unison::predictor
