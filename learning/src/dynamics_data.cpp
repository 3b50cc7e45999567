#include "unison/learning/dynamics_data.hpp"

#include "unison/sim/world.hpp"

namespace unison {

DynamicsEpisodeGenerator::DynamicsEpisodeGenerator(const ServerParams& sp, const PlayerType& type,
                                                   DynamicsEpisodeConfig cfg)
    : sp_(sp), type_(type), cfg_(cfg) {}

std::optional<BodyCommand> DynamicsEpisodeGenerator::random_command(Rng& rng) const {
  const double u = rng.uniform(0.0, 1.0);
  if (u < cfg_.dash_share) {
    // Forward dashes dominate play; other directions on a 45 degree grid or anywhere.
    const double k = rng.uniform(0.0, 1.0);
    const double dir = k < 0.5   ? 0.0
                       : k < 0.8 ? 45.0 * static_cast<double>(rng.uniform_int(-4, 4))
                                 : rng.uniform(-180.0, 180.0);
    const double power =
        rng.uniform(0.0, 1.0) < 0.4 ? sp_.max_dash_power : rng.uniform(0.0, sp_.max_dash_power);
    return BodyCommand{Dash{power, dir}};
  }
  if (u < cfg_.dash_share + cfg_.turn_share)
    return BodyCommand{Turn{rng.uniform(sp_.minmoment, sp_.maxmoment)}};
  return std::nullopt;
}

void DynamicsEpisodeGenerator::generate_episode(std::int64_t id, Rng& rng, DatasetBuilder& out) {
  const std::span<const PlayerType> types(&type_, 1);
  const sim::SimParams prm{sp_, types};
  sim::WorldState w;
  w.mode = PlayMode::PlayOn;
  w.ball.pos = Vec2{0.0, 1000.0};  // out of reach
  PlayerState p;
  p.id = PlayerId{Side::Left, 1};
  p.pos = {rng.uniform(-50.0, 50.0), rng.uniform(-32.0, 32.0)};
  p.body = Angle::deg(rng.uniform(-180.0, 180.0));
  const double vmax = type_.real_speed_max(sp_.max_dash_power) * type_.player_decay;
  p.vel = Vec2::polar(rng.uniform(0.0, vmax), Angle::deg(rng.uniform(-180.0, 180.0)));
  p.effort = rng.uniform(0.0, 1.0) < cfg_.tired_share ? rng.uniform(type_.effort_min, type_.effort_max)
                                                      : type_.effort_max;
  p.stamina = sp_.stamina_max;
  w.players.push_back(p);
  for (int k = 0; k < cfg_.cycles; ++k) {
    const PlayerState before = w.players.front();
    const auto cmd = random_command(rng);
    if (cmd) sim::apply_command(w, 0, *cmd, prm, rng);
    sim::advance(w, prm, rng);
    const PlayerState& after = w.players.front();
    const auto mb = predictor::MotionState::of(before);
    const auto f = predictor::dynamics_features(mb, before.effort, cmd, type_, sp_);
    const auto y = predictor::dynamics_targets(mb, predictor::MotionState::of(after));
    out.add(id, f, y);
  }
}

}  // namespace unison
