#include "hearing.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <cmath>

#include "game_log.hpp"
#include "player_sessions.hpp"
#include "unison/protocol/server_messages.hpp"

namespace unison::server {

std::string referee_hear_message(const RefereeEvent& e) {
  return fmt::format("(hear {} referee {})", e.time, e.message);
}

namespace {
/// [ms/s] mini::comm_breakdown_every / _max are in seconds of game time.
constexpr double kMsPerSecond = 1000.0;
}  // namespace

Hearing::Hearing(const Options& options, Match& match, PlayerSessions& sessions, GameLog& log, Rng& fault_rng,
                 ServerStats& stats)
    : options_(options), match_(match), sessions_(sessions), log_(log), fault_rng_(fault_rng), stats_(stats) {
  if (options_.mini.comm_breakdown_every > 0.0)
    next_breakdown_ = static_cast<Cycle>(
        std::lround(options_.mini.comm_breakdown_every * kMsPerSecond / options_.server.simulator_step));
}

double Hearing::cycles_per_second() const { return kMsPerSecond / options_.server.simulator_step; }

void Hearing::say(PlayerId from, Vec2 pos, std::string message) {
  says_.push_back(Say{from, pos, std::move(message)});
}

void Hearing::end_step() {
  for (Say& s : says_) {
    if (options_.mini.comm_drop > 0.0 && fault_rng_.bernoulli(options_.mini.comm_drop)) {
      ++stats_.says_dropped;
      continue;
    }
    says_to_deliver_.push_back(std::move(s));
  }
  says_.clear();
}

void Hearing::hear_referee(PlayerSession& c) const {
  for (const RefereeEvent& e : referee_) {
    if (!e.heard) continue;
    c.send(referee_hear_message(e));
  }
}

void Hearing::hear_says(PlayerSession& c, std::string& buf) {
  const ServerParams& sp = options_.server;
  if (const PlayerState* me = match_.player(c.id)) {
    c.hear_cap_our = std::min(sp.hear_max, c.hear_cap_our + sp.hear_inc);
    c.hear_cap_opp = std::min(sp.hear_max, c.hear_cap_opp + sp.hear_inc);
    const bool breakdown = in_breakdown();
    for (const Say& s : says_to_deliver_) {
      protocol::Hear h;
      h.time = match_.time();
      h.message = s.message;
      if (s.from == c.id) {
        h.from = protocol::Hear::From::Self;
      } else {
        if (me->pos.dist(s.pos) > sp.audio_cut_dist) continue;
        const bool our = s.from.side == c.id.side;
        if (our && (breakdown || !c.ear_our)) continue;
        if (!our && !c.ear_opp) continue;
        int& cap = our ? c.hear_cap_our : c.hear_cap_opp;
        const bool partial = our ? c.partial_our : c.partial_opp;
        h.from = our ? protocol::Hear::From::Teammate : protocol::Hear::From::Opponent;
        if (our) h.unum = s.from.unum;
        if (!partial && cap >= sp.hear_decay) {
          cap -= sp.hear_decay;
          // The direction from where the speaker is now, after the step (rcssserver flushes the
          // cached audio in the next cycle's sensors; golden/sensors: 49 of 49 hears fit the
          // speaker's new position, 40 its position when it spoke).
          const PlayerState* speaker = match_.player(s.from);
          h.dir = hear_direction(*me, speaker ? speaker->pos : s.pos);
        } else {
          h.message.reset();  // short form (hear T our U) / (hear T opp)
        }
      }
      buf = protocol::to_string(protocol::ServerMessage{h});
      c.send(buf);
    }
  }
  for (const std::string& h : trainer_says_) c.send(fmt::format("(hear {} coach {})", match_.time(), h));
}

void Hearing::end_sensors() {
  trainer_says_.clear();
  says_to_deliver_.clear();
  referee_.clear();
}

void Hearing::note_recoveries(int recoveries) {
  if (recoveries == recoveries_seen_) return;
  recoveries_seen_ = recoveries;
  refill_all();
}

void Hearing::refill_all() {
  for (const auto& c : sessions_.all()) c->hear_cap_our = c->hear_cap_opp = options_.server.hear_max;
}

bool Hearing::in_breakdown() const {
  const Cycle t = match_.time();
  return std::any_of(breakdowns_.begin(), breakdowns_.end(),
                     [t](const Breakdown& b) { return t >= b.start && t < b.end; });
}

void Hearing::update_faults() {
  const MiniParams& mp = options_.mini;
  const Cycle t = match_.time();
  if (mp.comm_breakdown_every > 0.0 && t >= next_breakdown_ && t > 0 && !match_.finished()) {
    const double dur_s = fault_rng_.uniform(0.0, std::max(0.0, mp.comm_breakdown_max));
    const Breakdown b{t, t + static_cast<Cycle>(std::lround(dur_s * cycles_per_second()))};
    breakdowns_.push_back(b);
    next_breakdown_ = t + static_cast<Cycle>(std::lround(mp.comm_breakdown_every * cycles_per_second()));
    log_.message(t, fmt::format("(comm_breakdown {} {})", b.start, b.end));
  }
}

}  // namespace unison::server
