#include "unison/predictor/features.hpp"

#include <algorithm>

namespace unison::predictor {

double projector_top_speed(const PlayerType& type, const ServerParams& sp) {
  return std::max(0.05, type.real_speed_max(sp.max_dash_power));
}

ProjectorFeatures projector_features(const MotionState& start, const TargetState& target,
                                     const PlayerType& type, const ServerParams& sp) {
  const double inv = 1.0 / projector_top_speed(type, sp);
  const Vec2 rel = target.pos - start.pos;
  const double d = rel.length();
  const Vec2 rel_ego = rel.rotated(-start.body);  // start egocentric frame
  const Vec2 vel_ego = start.vel.rotated(-start.body);
  const Angle a = rel_ego.dir();  // 0 for a zero vector
  const Angle o = target.body - start.body;
  const Angle b = d < 0.01 ? o : target.body - rel.dir();
  const double d_drift = (target.pos - (start.pos + start.vel)).length();
  return {d * inv, a.cos(),         a.sin(),         o.cos(),
          o.sin(), vel_ego.x * inv, vel_ego.y * inv, target.speed * inv,
          b.cos(), b.sin(),         d_drift * inv};
}

}  // namespace unison::predictor
