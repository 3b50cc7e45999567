// TimeRef: the end of each half and of the match.
#include "unison/server/match.hpp"
#include "unison/server/referee.hpp"

namespace unison::server {

void TimeRule::analyse(Match& m) {
  const auto& sp = m.params();
  if (m.mode() == PlayMode::TimeOver || m.mode() == PlayMode::BeforeKickOff) return;
  const Cycle t = m.time();
  if (t <= 0 || t == handled_at_) return;
  const int half = sp.half_time_cycles();
  const int normal = half * sp.nr_normal_halfs;
  const bool drawn = m.team(Side::Left).score == m.team(Side::Right).score;
  auto time_up = [&] {
    handled_at_ = t;
    m.announce("time_up");
    m.change_mode(PlayMode::TimeOver);
  };
  if (t < normal) {
    // End of a normal half: rcssserver says half_time and returns to before_kick_off.
    if (t % half == 0) {
      handled_at_ = t;
      m.announce("half_time");
      m.begin_next_half();
    }
    return;
  }
  if (t == normal) {
    if (!drawn || sp.nr_extra_halfs <= 0) return time_up();
    handled_at_ = t;
    m.announce("time_extended");
    m.begin_next_half();
    return;
  }
  // Extra halves.
  const int extra = sp.extra_half_time_cycles();
  if (extra <= 0) return time_up();
  const int into = t - normal;
  if (into % extra != 0) return;
  const int extra_done = into / extra;
  if (!drawn || extra_done >= sp.nr_extra_halfs) return time_up();
  handled_at_ = t;
  m.announce("time_extended");
  m.begin_next_half();
}

}  // namespace unison::server
