#include "unison/server/player_types.hpp"

namespace unison::server {

PlayerType random_player_type(const ServerParams& sp, const PlayerParams& pp, int id, Rng& rng) {
  const PlayerType base = PlayerType::default_type(sp);
  PlayerType t = base;
  constexpr int kMaxTrials = 1000;  // rcssserver HeteroPlayer: MAX_TRIAL
  for (int trial = 0; trial < kMaxTrials; ++trial) {
    t = base;
    t.id = id;
    auto draw = [&rng](double lo, double hi) { return lo < hi ? rng.uniform(lo, hi) : lo; };
    // speed_max trade-off (unused by default: range [0, 0]).
    double d = draw(pp.player_speed_max_delta_min, pp.player_speed_max_delta_max);
    t.player_speed_max = sp.player_speed_max + d;
    t.stamina_inc_max = sp.stamina_inc_max + d * pp.stamina_inc_max_delta_factor;
    // decay vs inertia.
    d = draw(pp.player_decay_delta_min, pp.player_decay_delta_max);
    t.player_decay = sp.player_decay + d;
    t.inertia_moment = sp.inertia_moment + d * pp.inertia_moment_delta_factor;
    // old dash_power_rate vs player_size (unused by default).
    d = draw(pp.dash_power_rate_delta_min, pp.dash_power_rate_delta_max);
    t.dash_power_rate = sp.dash_power_rate + d;
    t.player_size = sp.player_size + d * pp.player_size_delta_factor;
    // v8+ dash_power_rate vs stamina_inc_max.
    d = draw(pp.new_dash_power_rate_delta_min, pp.new_dash_power_rate_delta_max);
    t.dash_power_rate = sp.dash_power_rate + d;
    t.stamina_inc_max = sp.stamina_inc_max + d * pp.new_stamina_inc_max_delta_factor;
    // kickable margin vs kick_rand.
    d = draw(pp.kickable_margin_delta_min, pp.kickable_margin_delta_max);
    t.kickable_margin = sp.kickable_margin + d;
    t.kick_rand = sp.kick_rand + d * pp.kick_rand_delta_factor;
    // extra stamina vs effort.
    d = draw(pp.extra_stamina_delta_min, pp.extra_stamina_delta_max);
    t.extra_stamina = sp.extra_stamina + d;
    t.effort_max = sp.effort_init + d * pp.effort_max_delta_factor;
    t.effort_min = sp.effort_min + d * pp.effort_min_delta_factor;
    // v14 kick power rate, foul detection, catchable area stretch.
    d = draw(pp.kick_power_rate_delta_min, pp.kick_power_rate_delta_max);
    t.kick_power_rate = sp.kick_power_rate + d;
    t.foul_detect_probability = sp.foul_detect_probability + d * pp.foul_detect_probability_delta_factor;
    t.catchable_area_l_stretch = draw(pp.catchable_area_l_stretch_min, pp.catchable_area_l_stretch_max);

    const double top = sp.max_dash_power * t.dash_power_rate * t.effort_max / (1.0 - t.player_decay);
    if (top >= sp.player_speed_max_min && top <= t.player_speed_max) break;
  }
  return t;
}

std::vector<PlayerType> generate_player_types(const ServerParams& sp, const PlayerParams& pp,
                                              std::uint64_t seed) {
  std::vector<PlayerType> types;
  types.push_back(PlayerType::default_type(sp));
  SeededRng rng(seed);
  for (int id = 1; id < pp.player_types; ++id) types.push_back(random_player_type(sp, pp, id, rng));
  return types;
}

}  // namespace unison::server
