// auto_mode kick-off (Stadium's auto mode: wait for the teams, then kick_off_wait steps).
#include "unison/server/match.hpp"
#include "unison/server/referee.hpp"

namespace unison::server {

void AutoKickOffRule::analyse(Match& m) {
  const auto& sp = m.params();
  if (!sp.auto_mode || m.mode() != PlayMode::BeforeKickOff) return;
  const int l = m.player_count(Side::Left);
  const int r = m.player_count(Side::Right);
  const bool complete = l >= kMaxPlayers && r >= kMaxPlayers;
  // mode_age counts the before-kick-off steps; connect_wait lets incomplete teams play.
  const bool waited = l > 0 && r > 0 && m.mode_age() >= sp.connect_wait;
  if (!complete && !waited) {
    ready_steps_ = 0;
    return;
  }
  if (++ready_steps_ >= sp.kick_off_wait) m.kick_off(m.kick_off_side());
}

}  // namespace unison::server
