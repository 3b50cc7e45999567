#pragma once
// Heterogeneous player types (rcssserver heteroplayer.cpp HeteroPlayer ctor, SPEC §1.7): type 0
// is the default type of the server params; types 1..player_types-1 are drawn from
// player::random_seed. Each type draws one uniform delta per trade-off and is accepted only if
// its top speed 100*dash_power_rate*effort_max/(1-player_decay) lies in
// [player_speed_max_min, player_speed_max] (at most 1000 trials, as rcssserver; the last trial
// is kept if none passes).
//
// rcssserver draws with std::mt19937 through boost/std distributions, so the same seed gives
// different numbers here; the formulas and ranges are the server's.

#include <cstdint>
#include <vector>

#include "unison/base/rng.hpp"
#include "unison/model/params.hpp"

namespace unison::server {

/// One random type (id = `id`) drawn from `rng`.
PlayerType random_player_type(const ServerParams& sp, const PlayerParams& pp, int id, Rng& rng);
/// The whole table: type 0 default, then random types. `seed` < 0 means "from the clock" (the
/// caller passes a clock-derived seed); the table is a pure function of (sp, pp, seed).
std::vector<PlayerType> generate_player_types(const ServerParams& sp, const PlayerParams& pp,
                                              std::uint64_t seed);

}  // namespace unison::server
