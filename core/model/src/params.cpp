#include "unison/model/params.hpp"

namespace unison {

// rcssserver HeteroPlayer::HeteroPlayer() (default type): the type-0 fields copy the server params.
PlayerType PlayerType::default_type(const ServerParams& sp) {
  PlayerType t;
  t.id = 0;
  t.player_speed_max = sp.player_speed_max;
  t.stamina_inc_max = sp.stamina_inc_max;
  t.player_decay = sp.player_decay;
  t.inertia_moment = sp.inertia_moment;
  t.dash_power_rate = sp.dash_power_rate;
  t.player_size = sp.player_size;
  t.kickable_margin = sp.kickable_margin;
  t.kick_rand = sp.kick_rand;
  t.extra_stamina = sp.extra_stamina;
  t.effort_max = sp.effort_init;
  t.effort_min = sp.effort_min;
  t.kick_power_rate = sp.kick_power_rate;
  t.foul_detect_probability = sp.foul_detect_probability;
  t.dist_noise_rate = sp.dist_noise_rate;
  t.focus_dist_noise_rate = sp.focus_dist_noise_rate;
  t.land_dist_noise_rate = sp.land_dist_noise_rate;
  t.land_focus_dist_noise_rate = sp.land_focus_dist_noise_rate;
  return t;
}

}  // namespace unison
