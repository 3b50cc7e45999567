#include "unison/predictor/projector.hpp"

#include <algorithm>
#include <array>

namespace unison::predictor {

Projector::Projector(MlpModel m, const ServerParams& sp, const PlayerType& t)
    : model_(std::move(m)), sp_(sp), default_type_(t), fast_(model_) {}

Expected<Projector> Projector::from_model(MlpModel model, const ServerParams& sp,
                                          const PlayerType& default_type) {
  if (auto ok = model.validate(); !ok)
    return unexpected("invalid projector model: " + ok.error().to_string());
  if (model.kind != kProjectorKind) {
    return unexpected("model kind is '" + model.kind + "', expected '" + std::string(kProjectorKind) + "'");
  }
  if (model.feature_set != kProjectorFeatureSet) {
    return unexpected("projector feature set mismatch: the weights were trained on '" + model.feature_set +
                      "' but this build computes '" + std::string(kProjectorFeatureSet) +
                      "' (retrain with unison-train projector)");
  }
  if (model.net.num_inputs() != kProjectorNumFeatures || model.net.num_outputs() != 1) {
    return unexpected("projector network has " + std::to_string(model.net.num_inputs()) + " inputs and " +
                      std::to_string(model.net.num_outputs()) + " outputs, expected " +
                      std::to_string(kProjectorNumFeatures) + " and 1");
  }
  return Projector(std::move(model), sp, default_type);
}

Expected<Projector> Projector::load(const std::string& path, const ServerParams& sp,
                                    const PlayerType& default_type) {
  auto m = load_model(path);
  if (!m) return unexpected(m.error());
  auto p = from_model(std::move(*m), sp, default_type);
  if (!p) return unexpected(path + ": " + p.error().to_string());
  return p;
}

double Projector::cycles_to_reach(const MotionState& start, const TargetState& target,
                                  const PlayerType& type) const {
  // P knows targets only as far as its training drew them (kProjectorTrainingDistance), and
  // flattens out beyond: from 55 m on every target takes it ~60 cycles, so that far players all
  // look alike. A target farther than kProjectorReliableRun is reached through the point that far
  // on the straight line, with the target's own arrival state there, plus the rest of the way run
  // at top speed (continuous at the edge, and growing with the distance as running does).
  const double top = projector_top_speed(type, sp_);
  const Vec2 rel = target.pos - start.pos;
  const double d = rel.length();
  const double edge = kProjectorReliableRun * top;
  TargetState near = target;
  double rest = 0.0;
  if (d > edge) {
    near.pos = start.pos + rel * (edge / d);
    rest = (d - edge) / top;
  }
  const ProjectorFeatures f = projector_features(start, near, type, sp_);
  std::array<double, 1> out{};
  fast_.predict(f, out);
  return std::max(0.0, out[0]) + rest;
}

double Projector::cycles_via(const MotionState& start, const TargetState& intermediate,
                             const TargetState& target, const PlayerType& type) const {
  return cycles_to_reach(start, intermediate, type) + cycles_to_reach(intermediate.as_start(), target, type);
}

}  // namespace unison::predictor
