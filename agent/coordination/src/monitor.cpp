#include "unison/coordination/monitor.hpp"

#include "unison/base/rng.hpp"
#include "unison/sim/physics.hpp"

namespace unison::coordination {

bool StuckDetector::update(const predictor::Dynamics& delta, const predictor::MotionState& before,
                           double effort, const std::optional<BodyCommand>& cmd,
                           const predictor::MotionState& observed, const PlayerType& type) {
  return update_predicted(delta.predict(before, effort, cmd, type), before, observed);
}

bool StuckDetector::update_predicted(const predictor::MotionState& predicted,
                                     const predictor::MotionState& before,
                                     const predictor::MotionState& observed) {
  (void)before;
  const double pv = predicted.vel.length();
  if (pv < p_.min_predicted_speed) {
    // No commanded motion to compare with: the belief stays (a stuck robot that stops trying is
    // still stuck until it moves as told).
    return stuck_;
  }
  const double along = observed.vel.dot(predicted.vel) / pv;  // observed speed along the prediction
  const bool bad = along < p_.max_ratio * pv;
  if (bad) {
    ++bad_;
    good_ = 0;
    if (bad_ >= p_.cycles_to_stuck) stuck_ = true;
  } else {
    ++good_;
    bad_ = 0;
    if (good_ >= p_.cycles_to_free) stuck_ = false;
  }
  return stuck_;
}

void DeadDetector::observe_seen(Unum u, const Vec2& pos, long now) {
  auto& t = t_[static_cast<std::size_t>(u)];
  t.seen = now;
  if (!t.anchor || t.anchor->dist(pos) > p_.move_dist) {
    if (t.anchor) t.alive = now;  // moved since the last anchor
    t.anchor = pos;
  }
}

void DeadDetector::observe_heard(Unum u, long now) { t_[static_cast<std::size_t>(u)].alive = now; }

void DeadDetector::update(const WorldModel& wm, bool use_heard) {
  if (wm.play_mode() != PlayMode::PlayOn) return;
  ++now_;
  for (const auto& e : wm.players()) {
    if (e.side != wm.side() || !e.unum || *e.unum < 1 || *e.unum > kMaxPlayers) continue;
    if (e.age == 0 && !e.heard) observe_seen(*e.unum, e.pos, now_);
  }
  if (!use_heard) return;
  for (Unum u = 1; u <= kMaxPlayers; ++u) {
    const auto& h = wm.heard(u);
    if (!h || h->time == heard_time_[static_cast<std::size_t>(u)]) continue;
    heard_time_[static_cast<std::size_t>(u)] = h->time;
    observe_heard(u, now_);
  }
}

bool DeadDetector::dead(Unum u) const {
  if (u < 1 || u > kMaxPlayers) return false;
  const auto& t = t_[static_cast<std::size_t>(u)];
  // Dead: no evidence of life for silent_cycles, and sighted in that time (standing still);
  // a teammate we never look at is not declared dead by us.
  return now_ - t.alive > p_.silent_cycles && t.seen >= 0 && now_ - t.seen <= p_.silent_cycles;
}

std::vector<Unum> DeadDetector::dead_list() const {
  std::vector<Unum> out;
  for (Unum u = 1; u <= kMaxPlayers; ++u)
    if (dead(u)) out.push_back(u);
  return out;
}

bool handler_slot(Cycle time) { return time % 3 != 0; }

bool speaks_now(Cycle time, Unum me, bool i_handle_ball, bool ball_handled) {
  const auto turn_of = [me](Cycle k) { return static_cast<Unum>(k % kMaxPlayers) + 1 == me; };
  if (!ball_handled) return turn_of(time);
  if (handler_slot(time)) return i_handle_ball;
  return turn_of(time / 3);
}

namespace {

/// The ball a player's command sends this cycle, noise-free: `act` applies the command to the player
/// and the ball (false: the ball is not moved), then both take their step.
template <typename Act>
std::optional<KickedBall> said_after(const PlayerState& self, const BallState& ball, const PlayerType& type,
                                     const ServerParams& sp, Act act) {
  PlayerState p = self;
  BallState b = ball;
  b.accel = {};
  ZeroNoiseRng rng;  // a tackle succeeds when its chance is above one half (those the skill chooses)
  if (!act(p, b, rng)) return std::nullopt;
  BallState next = b;
  sim::move_ball(next, sp, rng);
  sim::move_player(p, type, sp, rng);
  KickedBall k;
  k.said.pos = ball.pos;
  // The velocity of the step (next.pos - pos): decay applies after the move in rcssserver.
  k.said.vel = next.pos - ball.pos;
  k.leaves = p.pos.dist(next.pos) > type.kickable_area(sp.ball_size);
  return k;
}

}  // namespace

std::optional<KickedBall> ball_after_own_kick(const PlayerState& self, const BallState& ball,
                                              const Kick& kick, const PlayerType& type,
                                              const ServerParams& sp) {
  return said_after(self, ball, type, sp, [&](PlayerState& p, BallState& b, Rng& rng) {
    return sim::apply_kick(p, b, kick, type, sp, PlayMode::PlayOn, rng).kicked;
  });
}

std::optional<KickedBall> ball_after_own_tackle(const PlayerState& self, const BallState& ball,
                                                const Tackle& tackle, const PlayerType& type,
                                                const ServerParams& sp) {
  auto r = said_after(self, ball, type, sp, [&](PlayerState& p, BallState& b, Rng& rng) {
    return sim::apply_tackle(p, b, tackle, false, type, sp, PlayMode::PlayOn, rng).ball_pushed;
  });
  if (r) r->leaves = true;  // the tackler is frozen: it plays the ball no more
  return r;
}

}  // namespace unison::coordination
