// TimeRef: the end of each half, of normal time, of the extra halves and of the match.
#include "unison/server/match.hpp"
#include "unison/server/referee.hpp"

namespace unison::server {

void TimeRule::analyse(Match& m) {
  const PlayMode pm = m.mode();
  // The clock stands before a kick-off and in the stoppages; nothing to decide there.
  if (pm == PlayMode::BeforeKickOff || pm == PlayMode::TimeOver || is_stoppage(pm)) return;
  const auto& sp = m.params();
  const int half = sp.half_time_cycles();
  if (half <= 0) return;  // a negative half_time: no time limit (rcssserver)
  const Cycle t = m.time();
  const int normal = half * sp.nr_normal_halfs;
  const int extra = sp.extra_half_time_cycles();
  const int maximum = normal + extra * sp.nr_extra_halfs;
  const bool drawn = m.team(Side::Left).score == m.team(Side::Right).score;
  auto time_up = [&](const char* message) {
    m.announce(message);
    m.change_mode(PlayMode::TimeOver);
  };
  auto next_half = [&](const char* message) {
    ++halves_done_;
    m.announce(message);
    m.begin_next_half();
  };

  if (t >= maximum) {
    // A draw with penalty shoot-outs enabled is PenaltyRule's (it runs later in this step).
    if (sp.penalty_shoot_outs && drawn) return;
    return time_up("time_up");
  }
  if (t >= normal) {
    // Normal time is over and extra time is configured.
    const int extra_count = halves_done_ + 1 - sp.nr_normal_halfs;
    if (!m.team_enabled(Side::Left) || !m.team_enabled(Side::Right)) return time_up("time_up_without_a_team");
    // golden_goal: in extra time the first goal ends the match.
    if (sp.golden_goal && !drawn) return time_up("time_up");
    if (t >= normal + extra * extra_count) {
      // At the end of normal time a decided game is over; otherwise the next extra half.
      if (extra_count == 0 && !drawn) return time_up("time_up");
      next_half("time_extended");
    }
    return;
  }
  if (t >= half * (halves_done_ + 1)) next_half("half_time");
}

}  // namespace unison::server
