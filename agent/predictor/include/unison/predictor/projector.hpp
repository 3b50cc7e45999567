#pragma once
// The neural projector P (paper section 3.2, eq. 7): an MLP with two hidden layers that predicts
// the cycles a player needs from a start state to a target state, as the go-to-state driver
// (drive.hpp) would take them in core/sim with the server's noise. Trained by
// `unison-train projector` (learning/), weights in learning/models/projector.nn.
//
// Inference is allocation-free (features on the stack; the network in single precision with its
// buffers made once at construction: FloatMlp). Because of those buffers, one Projector must not
// be used from two threads at once; copy it per thread.

#include <string>

#include "unison/base/expected.hpp"
#include "unison/model/params.hpp"
#include "unison/nn/float_mlp.hpp"
#include "unison/nn/model.hpp"
#include "unison/predictor/features.hpp"

namespace unison::predictor {

/// The `kind` a projector weight file declares.
inline constexpr std::string_view kProjectorKind = "projector";

class Projector {
 public:
  /// Wraps a trained model. Errors: kind is not "projector", the feature set is not
  /// kProjectorFeatureSet (a file made with another feature definition: retrain), the network
  /// does not take kProjectorNumFeatures inputs or give one output, or the model is invalid.
  /// `sp` and `default_type` are copied (the type used by the 2-argument cycles_to_reach).
  static Expected<Projector> from_model(MlpModel model, const ServerParams& sp,
                                        const PlayerType& default_type);
  /// load_model(path) + from_model(); errors are prefixed with the path.
  static Expected<Projector> load(const std::string& path, const ServerParams& sp,
                                  const PlayerType& default_type);

  /// Predicted cycles [>= 0] for a player of `type` from `start` to `target`.
  [[nodiscard]] double cycles_to_reach(const MotionState& start, const TargetState& target,
                                       const PlayerType& type) const;
  /// Same for the default type given at construction.
  [[nodiscard]] double cycles_to_reach(const MotionState& start, const TargetState& target) const {
    return cycles_to_reach(start, target, default_type_);
  }
  /// Paper eq. 8: the time through an intermediate state ζi of a planned path,
  /// P(ζs, ζi) + P(ζi, ζt), with ζi taken as the start of the second leg (TargetState::as_start).
  [[nodiscard]] double cycles_via(const MotionState& start, const TargetState& intermediate,
                                  const TargetState& target, const PlayerType& type) const;
  [[nodiscard]] double cycles_via(const MotionState& start, const TargetState& intermediate,
                                  const TargetState& target) const {
    return cycles_via(start, intermediate, target, default_type_);
  }

  [[nodiscard]] const MlpModel& model() const { return model_; }

 private:
  Projector(MlpModel m, const ServerParams& sp, const PlayerType& t);
  MlpModel model_;
  ServerParams sp_;
  PlayerType default_type_;
  FloatMlp fast_;  // the network in float for inference (its buffers: one object per thread)
};

}  // namespace unison::predictor
