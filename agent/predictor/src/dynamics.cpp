#include "unison/predictor/dynamics.hpp"

#include <algorithm>
#include <variant>

namespace unison::predictor {

DynamicsFeatures dynamics_features(const MotionState& s, double effort, const std::optional<BodyCommand>& cmd,
                                   const PlayerType& type, const ServerParams& sp) {
  const double inv = 1.0 / std::max(0.05, type.real_speed_max(sp.max_dash_power));
  const Vec2 v = s.vel.rotated(-s.body);
  DynamicsFeatures f{v.x * inv, v.y * inv, effort, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, s.vel.length() * inv};
  if (cmd) {
    if (const auto* d = std::get_if<Dash>(&*cmd); d != nullptr && !d->bipedal()) {
      const Angle dir = Angle::deg(d->dir.value_or(0.0));
      f[3] = 1.0;
      f[4] = std::clamp(d->power, sp.min_dash_power, sp.max_dash_power) / sp.max_dash_power;
      f[5] = dir.cos();
      f[6] = dir.sin();
    } else if (const auto* t = std::get_if<Turn>(&*cmd)) {
      f[7] = 1.0;
      f[8] = std::clamp(t->moment, sp.minmoment, sp.maxmoment) / sp.maxmoment;
    }
  }
  return f;
}

DynamicsOutputs dynamics_targets(const MotionState& before, const MotionState& after) {
  const Vec2 dp = (after.pos - before.pos).rotated(-before.body);
  const Vec2 v = after.vel.rotated(-before.body);
  return {dp.x, dp.y, v.x, v.y, (after.body - before.body).deg()};
}

MotionState apply_dynamics_outputs(const MotionState& before, const DynamicsOutputs& out) {
  return {before.pos + Vec2{out[0], out[1]}.rotated(before.body), Vec2{out[2], out[3]}.rotated(before.body),
          before.body + Angle::deg(out[4])};
}

Dynamics::Dynamics(MlpModel m, const ServerParams& sp, const PlayerType& t)
    : model_(std::move(m)), sp_(sp), default_type_(t), fast_(model_) {}

Expected<Dynamics> Dynamics::from_model(MlpModel model, const ServerParams& sp,
                                        const PlayerType& default_type) {
  if (auto ok = model.validate(); !ok) return unexpected("invalid dynamics model: " + ok.error().to_string());
  if (model.kind != kDynamicsKind) {
    return unexpected("model kind is '" + model.kind + "', expected '" + std::string(kDynamicsKind) + "'");
  }
  if (model.feature_set != kDynamicsFeatureSet) {
    return unexpected("dynamics feature set mismatch: the weights were trained on '" + model.feature_set +
                      "' but this build computes '" + std::string(kDynamicsFeatureSet) +
                      "' (retrain with unison-train dynamics)");
  }
  if (model.net.num_inputs() != kDynamicsNumFeatures || model.net.num_outputs() != kDynamicsNumOutputs) {
    return unexpected("dynamics network has " + std::to_string(model.net.num_inputs()) + " inputs and " +
                      std::to_string(model.net.num_outputs()) + " outputs, expected " +
                      std::to_string(kDynamicsNumFeatures) + " and " + std::to_string(kDynamicsNumOutputs));
  }
  return Dynamics(std::move(model), sp, default_type);
}

Expected<Dynamics> Dynamics::load(const std::string& path, const ServerParams& sp,
                                  const PlayerType& default_type) {
  auto m = load_model(path);
  if (!m) return unexpected(m.error());
  auto d = from_model(std::move(*m), sp, default_type);
  if (!d) return unexpected(path + ": " + d.error().to_string());
  return d;
}

MotionState Dynamics::predict(const MotionState& s, double effort, const std::optional<BodyCommand>& cmd,
                              const PlayerType& type) const {
  const DynamicsFeatures f = dynamics_features(s, effort, cmd, type, sp_);
  DynamicsOutputs out{};
  fast_.predict(f, out);
  return apply_dynamics_outputs(s, out);
}

}  // namespace unison::predictor
