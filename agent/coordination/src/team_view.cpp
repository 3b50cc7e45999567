#include "unison/coordination/team_view.hpp"

#include <algorithm>

#include "unison/sim/closed_form.hpp"

namespace unison::coordination {

const Mate* TeamView::mate(Unum u) const {
  for (const auto& m : mates)
    if (m.unum == u) return &m;
  return nullptr;
}

int TeamView::index_of(Unum u) const {
  for (std::size_t i = 0; i < mates.size(); ++i)
    if (mates[i].unum == u) return static_cast<int>(i);
  return -1;
}

TeamView build_own_view(const WorldModel& wm, const ViewMemory& mem, const ViewParams& p) {
  TeamView v;
  v.viewer = wm.unum();
  v.side = wm.side();
  v.mode = wm.play_mode();
  v.time = wm.time();
  v.setplay_elapsed = mem.setplay_elapsed;
  v.ball_known = wm.ball().known;
  v.ball = wm.ball().state;
  v.ball.accel = {};
  v.ball_sigma = wm.ball().pos_sigma;
  // The freshest track per teammate number.
  std::array<const PlayerEstimate*, kMaxPlayers + 1> best{};
  for (const auto& e : wm.players()) {
    if (e.side == wm.side() && e.unum && *e.unum >= 1 && *e.unum <= kMaxPlayers && *e.unum != wm.unum()) {
      auto& b = best[static_cast<std::size_t>(*e.unum)];
      if (!b || e.age < b->age) b = &e;
    } else if (e.side == opposite(wm.side()) && e.age <= p.opp_max_age) {
      v.opps.push_back(Opponent{e.pos, e.vel, e.goalie});
    }
  }
  for (Unum u = 1; u <= kMaxPlayers; ++u) {
    const auto iu = static_cast<std::size_t>(u);
    if (mem.dead[iu] && u != wm.unum()) continue;
    Mate m;
    m.unum = u;
    m.previous = mem.previous[iu];
    m.handling_for = mem.handling_for[iu];
    m.previous_partner = mem.previous_partner[iu];
    m.stuck = mem.stuck[iu];
    if (const auto& c = mem.claim[iu]; c && c->age <= p.claim_max_age) m.claim = c;
    const int t = wm.type_of(u);
    m.type_id = t >= 0 && static_cast<std::size_t>(t) < wm.player_types().size() ? t : 0;
    if (u == wm.unum()) {
      m.goalie = wm.goalie();
      m.state = predictor::MotionState::of(wm.self().state);
      m.sigma = wm.self().pos_sigma;
      m.frozen = wm.self().tackle_expires > 0;
    } else if (const auto* e = best[iu]; e && e->age <= p.mate_max_age) {
      m.goalie = e->goalie;
      // Seen tackling (frozen for tackle_cycles) in a sighting of the last 2 cycles: the track's age
      // alone is no evidence, as a say renews it (age 1) and keeps the marker of an older sighting.
      m.frozen = e->tackling && e->last_seen >= 0 && wm.time() - e->last_seen <= 2;
      m.state.pos = e->pos;
      m.state.vel = e->vel;
      // Unknown body: the direction it moves in, else towards the ball.
      m.state.body = e->body                  ? *e->body
                     : e->vel.length() > 0.05 ? e->vel.dir()
                                              : (wm.ball().state.pos - e->pos).dir();
      m.sigma = e->pos_sigma + p.mate_sigma_growth * e->age;
      // Not seen this cycle: it went on with its task since (the track only knows its decayed
      // velocity, which a running player renews every cycle).
      // Not for go2ball: believing a teammate runs to the ball because we assigned it would
      // confirm itself (and leave the ball to nobody when it does not). Not for pass2player: its
      // target is where the ball is kicked to (the receiver), while the passer stays at the ball
      // (moving it away would make the pass infeasible in this view and the receiver not wait).
      if (const auto& tgt = mem.previous_target[iu];
          e->age > 0 && tgt && mem.previous[iu] != Task::Go2Ball && mem.previous[iu] != Task::Pass2Player) {
        const Task prev = mem.previous[iu];
        const double speed = (prev == Task::GoHome || prev == Task::SetPlay || prev == Task::Goalie)
                                 ? p.home_speed
                                 : p.task_speed;
        const Vec2 to = *tgt - m.state.pos;
        const double step = std::min(to.length(), speed * e->age);
        if (step > 0.1) {
          m.state.pos = m.state.pos + to.with_length(step);
          m.state.body = to.dir();
          m.state.vel = to.with_length(std::min(step, speed * 0.5));
        }
      }
    } else {
      m.known = false;
      m.sigma = 30.0;
    }
    // The goalie is number 1 (scripts/start-team.sh connects it first) unless a track says so.
    if (u != wm.unum() && u == 1 && !wm.goalie()) m.goalie = true;
    v.mates.push_back(m);
  }
  return v;
}

TeamView build_teammate_view(const TeamView& own, const WorldModel& wm, Unum j, bool use_heard,
                             const ViewParams& p) {
  TeamView v = own;
  v.viewer = j;
  if (!use_heard) return v;
  const auto& h = wm.heard(j);
  if (!h || !h->say || !h->say->ball) return v;
  // The say was made the cycle before it was heard; advance the ball to now.
  const int steps = static_cast<int>(wm.time() - h->time) + 1;
  if (steps > p.heard_ball_max_age || steps < 0) return v;
  const double d = h->say->sender_pos.dist(*h->say->ball);
  const double sigma = 0.1 + 0.03 * d + p.heard_ball_sigma_growth * steps;
  if (own.ball_known && sigma >= own.ball_sigma) return v;
  BallState b{*h->say->ball, h->say->ball_vel.value_or(Vec2{}), {}};
  const double decay = wm.server_params().ball_decay;
  v.ball.pos = sim::ball_position_after(b, steps, decay);
  v.ball.vel = sim::ball_velocity_after(b, steps, decay);
  v.ball_sigma = sigma;
  v.ball_known = true;
  return v;
}

}  // namespace unison::coordination
