// auto_mode kick-off (Stadium::checkAutoMode: wait for the teams, then kick_off_wait steps).
#include <algorithm>

#include "unison/server/match.hpp"
#include "unison/server/referee.hpp"

namespace unison::server {

void AutoKickOffRule::analyse(Match& m) {
  const auto& sp = m.params();
  if (!sp.auto_mode) return;
  const int maximum =
      sp.half_time_cycles() * sp.nr_normal_halfs + sp.extra_half_time_cycles() * sp.nr_extra_halfs;
  if (m.mode() != PlayMode::BeforeKickOff || m.time() >= maximum) {
    // Outside before_kick_off both countdowns start again (for the next half).
    kick_off_wait_.reset();
    connect_wait_.reset();
    return;
  }
  if (!kick_off_wait_) kick_off_wait_ = std::max(0, sp.kick_off_wait);
  if (!connect_wait_) connect_wait_ = std::max(0, sp.connect_wait);
  // Both teams complete (or any later half): kick_off_wait; otherwise connect_wait lets an
  // incomplete match (even one without a second team) start.
  const bool complete = m.player_count(Side::Left) + m.player_count(Side::Right) == 2 * kMaxPlayers;
  int& countdown = complete || m.time() > 0 ? *kick_off_wait_ : *connect_wait_;
  if (countdown > 0) --countdown;
  if (*kick_off_wait_ <= 0 || *connect_wait_ <= 0) {
    kick_off_wait_.reset();
    connect_wait_.reset();
    m.start_half_kick_off(m.kick_off_side());
  }
}

}  // namespace unison::server
