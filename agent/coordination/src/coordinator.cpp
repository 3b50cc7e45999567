#include "unison/coordination/coordinator.hpp"

#include <algorithm>
#include <limits>
#include <utility>

#include "unison/coordination/assignment.hpp"

namespace unison::coordination {
namespace {

bool same_inputs(const TeamView& a, const TeamView& b) {
  return a.ball_known == b.ball_known && a.ball == b.ball && a.ball_sigma == b.ball_sigma;
}

/// a's claim on the ball is better than b's (lower cost in the claimant's own view, then number).
bool better_claim(const Entry& a, const Entry& b) {
  const double ca = a.cost.value_or(kInfeasible), cb = b.cost.value_or(kInfeasible);
  return ca < cb || (ca == cb && a.unum < b.unum);
}

/// The ball leaves the passer's reach next step (not the first kick of a multi-kick pass, which
/// keeps it at the foot).
bool leaves_passer(const TeamView& own, const Mate& passer, const CostModel& m) {
  const double reach = m.type_of(passer).kickable_area(m.prm().server.ball_size);
  return passer.state.pos.dist(own.ball.pos + own.ball.vel) > reach;
}

/// The ball flies (not held) towards `pos` within the pass cone.
bool flies_towards(const TeamView& own, const Vec2& pos, const CoordParams& p) {
  const Vec2 vel = own.ball.vel;
  return vel.length() >= p.claim_hold_speed &&
         std::fabs(((pos - own.ball.pos).dir() - vel.dir()).deg()) <= p.pass_played_cone;
}

}  // namespace

bool pass_played(const TeamView& own, const Entry& mine, const CostModel& m, const CoordParams& p) {
  if (own.mode != PlayMode::PlayOn || !own.ball_known) return false;
  // The passer: the own view's (receive_pass from it), else the teammate that said it passes to
  // this agent (the own view, seeing the ball fly, may no longer make this agent the receiver).
  const Mate* passer = mine.task == Task::ReceivePass && mine.partner ? own.mate(*mine.partner) : nullptr;
  if (!passer)
    for (const auto& x : own.mates)
      if (x.unum != own.viewer && x.claim && x.claim->pass_to == own.viewer) passer = &x;
  const Mate* self = own.mate(own.viewer);
  if (!passer || !self || !passer->claim || passer->claim->pass_to != own.viewer) return false;
  // The pass itself, not the first kick of a multi-kick pass (which keeps the ball at the passer
  // and leaves the receiver's receive_pass valid): the ball heads for this agent and leaves the
  // passer's reach next step. Our restart kicker's handoff (handoff_after_kick) is a dribble,
  // slower and sent where the play goes, not to the receiver: only its reach counts.
  if (passer->restart == RestartKick::None && !passer->claim->handoff &&
      !flies_towards(own, self->state.pos, p))
    return false;
  return leaves_passer(own, *passer, m);
}

bool kicker_claims_free_ball(const Mate& kicker) {
  return kicker.claim && kicker.claim->age == 0 && kicker.claim->handling && !kicker.claim->pass_to;
}

bool yields_to_standing_claim(const TeamView& own, Unum u) {
  if (!own.claims_on) return false;
  const Mate* x = own.mate(u);
  if (x && x->claim && x->claim->handling) return false;
  return std::any_of(own.mates.begin(), own.mates.end(), [&](const Mate& c) {
    return c.unum != u && c.claim && c.claim->handling && !c.claim->pass_to;
  });
}

namespace {
/// The own view with the ball one step on after the viewer's kick.
TeamView view_after_kick(const TeamView& own, const BallState& kicked, double ball_decay) {
  TeamView v = own;
  v.ball_known = true;
  v.ball.pos = kicked.pos + kicked.vel;
  v.ball.vel = kicked.vel * ball_decay;
  return v;
}
}  // namespace

std::optional<double> claim_after_kick(const TeamView& own, const BallState& kicked, double ball_decay,
                                       const CostModel& m, const FormationSet& f, const CoordParams& p) {
  if (own.mode != PlayMode::PlayOn) return std::nullopt;
  const TeamAssignment a = assign_team(view_after_kick(own, kicked, ball_decay), m, f, p);
  const Entry* e = a.of(own.viewer);
  if (!e || e->task != Task::Go2Ball) return std::nullopt;
  return e->cost.value_or(static_cast<double>(kSayIntentMaxCost));
}

std::optional<Unum> handoff_after_kick(const TeamView& own, const BallState& kicked, double ball_decay,
                                       const CostModel& m, const FormationSet& f, const CoordParams& p) {
  // The kick of our set play itself puts the ball in play (play_on next cycle) and binds the kicker
  // at once; a goal kick's ball is in play only once it has left the penalty area.
  const bool setplay_kick =
      our_restart(own.mode, own.side) && own.mode != sided(PlayMode::GoalKickLeft, own.side);
  if (own.mode != PlayMode::PlayOn && !setplay_kick) return std::nullopt;
  TeamView v = view_after_kick(own, kicked, ball_decay);
  v.mode = PlayMode::PlayOn;
  for (auto& x : v.mates)
    if (x.unum == own.viewer) x.restart = RestartKick::Done;  // barred from the ball it sent
  const TeamAssignment a = assign_team(v, m, f, p);
  const auto hs = a.ball_handlers();
  if (hs.size() != 1 || hs.front() == own.viewer) return std::nullopt;
  const Entry* e = a.of(hs.front());
  if (!e || e->task != Task::Go2Ball) return std::nullopt;
  return hs.front();
}

TeamDecision simulate_team(const TeamView& own, std::span<const TeamView> mate_views, const CostModel& m,
                           const FormationSet& f, const CoordParams& p, bool always_recompute) {
  TeamDecision d;
  d.own = assign_team(own, m, f, p);
  d.phase = d.own.phase;
  const Unum me = own.viewer;
  if (const Entry* e = d.own.of(me)) d.mine = *e;
  d.mine.unum = me;
  // Each teammate's part, from its own (simulated) view.
  std::vector<Entry> sim;
  std::vector<TeamAssignment> sim_asg;
  for (const auto& mate : own.mates) {
    if (mate.unum == me) continue;
    const TeamView* vj = nullptr;
    for (const auto& v : mate_views)
      if (v.viewer == mate.unum) vj = &v;
    if (!vj || (!always_recompute && same_inputs(*vj, own))) {
      sim.push_back(d.own.of(mate.unum) ? *d.own.of(mate.unum) : Entry{mate.unum});
      sim_asg.push_back(d.own);
      continue;
    }
    ++d.views_computed;
    TeamAssignment a = assign_team(*vj, m, f, p);
    sim.push_back(a.of(mate.unum) ? *a.of(mate.unum) : Entry{mate.unum});
    sim_asg.push_back(std::move(a));
  }
  const Mate* self = own.mate(me);
  const bool frozen = self && (self->frozen || self->stuck);
  if (own.claims_on) {
    // Communication on: the said intents decide ball conflicts (every claimant compares the same
    // said numbers), the simulation only shows who would go.
    std::vector<const Mate*> claimants;
    // (Our restart kicker may not play the ball; its handoff, a pass claim, stands for its receiver.
    // A pass claim counts while it stands: docs/coordination-notes.md, standing pass claims.)
    for (const auto& m8 : own.mates)
      if (m8.unum != me && m8.claim && m8.claim->handling && m8.claim->pass_to != me &&
          (!m8.frozen || m8.claim->handoff) && (!m8.stuck || m8.claim->handoff) &&
          (m8.restart != RestartKick::Done || m8.claim->pass_to))
        claimants.push_back(&m8);
    // (A pass claim is no claim on the ball once the pass is played: the receiver goes.)
    const bool i_claimed = self && self->claim && self->claim->handling && !self->claim->pass_to;
    d.i_claimed = i_claimed;
    for (const Mate* c : claimants) d.claimants.push_back(c->unum);
    // Both said they handle the ball: the lower said cost (less the cycles since) keeps it, then
    // the lower number, which both compute alike from the same two messages.
    const auto beats = [&](const Mate* c) {
      const double c_now = c->claim->cost - c->claim->age, me_now = self->claim->cost - self->claim->age;
      return c_now < me_now || (c_now == me_now && c->unum < me);
    };
    const bool i_win = i_claimed && std::none_of(claimants.begin(), claimants.end(), beats);
    if (d.mine.task == Task::Go2Ball) {
      const double my_cost = d.mine.cost.value_or(kInfeasible);
      for (const Mate* c : claimants) {
        bool yield = false;
        if (i_claimed) {
          yield = beats(c);
        } else {
          // A newcomer: the claimant keeps the ball unless this agent is clearly faster. Then it
          // challenges: it says its claim now but goes only next cycle, when the claimant has
          // heard it too and both compare the same two said costs (no cycle with two handlers).
          const double c_now = c->claim->cost - (c->claim->age + 1);
          yield = true;
          // Only in the ball handler's speaking cycles (speaks_now), when the claimant speaks too
          // and each hears the other.
          if (my_cost + p.claim_take_margin < c_now && handler_slot(own.time)) d.challenge = my_cost;
        }
        if (yield) {
          const TeamAssignment a = assign_team_excluding_ball(own, m, f, p, me);
          if (const Entry* x = a.of(me)) d.mine = *x;
          d.yielded = true;
          break;
        }
      }
    }
    if (d.mine.task == Task::Go2Ball && claimants.empty() && !i_claimed && own.mode == PlayMode::PlayOn &&
        own.claims_on && own.silent_yields < p.silent_yield_max) {
      // Nobody said a claim yet: the simulation shows who else goes. Only while teammates are
      // heard, as the yield relies on the other's claim being heard within silent_yield_max cycles
      // (docs/coordination-notes.md: silent newcomers). The order (holding the ball in its view,
      // handled the ball last cycle, number) is computed alike by both sides from their memories
      // of last cycle's team assignment, so that of two newcomers that see each other go exactly
      // one yields.
      const auto rank = [&](Unum u, Task now) {
        const Mate* x = own.mate(u);
        const int r = needs_ball(now) ? 0 : (x && is_ball_handling(x->previous)) ? 1 : 2;
        return std::pair{r, u};
      };
      const auto my_rank = rank(me, d.mine.task);
      for (const auto& e : sim) {
        const Mate* j = own.mate(e.unum);
        if (!is_ball_handling(e.task) || !j || j->frozen || j->stuck) continue;
        if (rank(e.unum, e.task) < my_rank) {
          const TeamAssignment a = assign_team_excluding_ball(own, m, f, p, me);
          if (const Entry* x = a.of(me)) d.mine = *x;
          d.yielded = true;
          d.sim_yielded = true;
          break;
        }
      }
    }
    if (!is_ball_handling(d.mine.task) && own.mode == PlayMode::PlayOn && d.mine.task != Task::GetUnstuck &&
        !frozen && d.mine.task != Task::ReceivePass && i_win) {  // a pass to it comes first
      // The incumbent: it said it handles the ball and no other claim beats it, so nobody else
      // goes (the others yield to its claim): it keeps the ball although its own view now prefers
      // a teammate, until that teammate says it takes it.
      const auto hs = d.own.ball_handlers();
      if (!hs.empty() && std::find(hs.begin(), hs.end(), me) == hs.end()) {
        const TeamAssignment a = assign_team_ball_to(own, m, f, p, me);
        if (const Entry* x = a.of(me); x && x->task == Task::Go2Ball) {
          d.mine = *x;
          d.kept = true;
        } else if (p.release_handoff && hs.size() == 1) {
          // It may no longer play the ball (go2ball infeasible for it: a goalie whose ball left
          // the penalty area): it hands the ball to the own view's handler, which yields to its
          // claim until then. It goes on for this cycle, in which it says the handoff, so that the
          // ball is not left to nobody while the receiver learns of it (pass_played next cycle).
          d.mine = Entry{me, Task::Go2Ball, std::nullopt, std::nullopt, std::nullopt};
          d.kept = true;
          d.release_to = hs.front();
        }
      }
    }
    if (!is_ball_handling(d.mine.task) && own.mode == PlayMode::PlayOn && d.mine.task != Task::GetUnstuck &&
        !frozen && claimants.empty() && !d.yielded && !i_claimed) {
      // Nobody said it handles the ball: the handler of the own view (believed so last cycle
      // too, so that it had the time to say it) does not; the next best takes it.
      const auto hs = d.own.ball_handlers();
      if (hs.size() == 1 && hs.front() != me) {
        const Mate* j = own.mate(hs.front());
        // Two cycles of belief: one alone may be a simulation error of last cycle while j only
        // now starts to go (a newcomer that has had no speaking slot yet), and both would go.
        // j's silence is evidence only when the cycles it was believed to handle the ball include
        // a handler slot (speaks_now), in which it would have said its claim (any two cycles do;
        // docs/coordination-notes.md: silent takeover).
        const bool j_had_slot = j && (j->handling_for >= 2 || handler_slot(own.time - 1));
        // Our restart kicker with the ball still at its foot (RestartKick::Compound) said no claim
        // in the set play, and its compound kick is legal: it plays the ball, and the ball is taken
        // when it has left the kicker (RestartKick::Done bars the kicker in every view).
        if (j && is_ball_handling(j->previous) && j->handling_for >= p.takeover_belief && j_had_slot &&
            j->restart != RestartKick::Compound && !(j->claim && j->claim->handling)) {
          const TeamAssignment a = assign_team_excluding_ball(own, m, f, p, j->unum);
          if (const Entry* x = a.of(me); x && x->task == Task::Go2Ball) {
            d.mine = *x;
            d.took_over = TakeOver::SilentHandler;
          }
        }
      }
    }
    if (self && self->stuck && i_claimed && own.mode == PlayMode::PlayOn && p.release_handoff) {
      // It claimed the ball and is stuck now (get_unstuck): the others yield to its claim until
      // they learn of it. It hands the ball at once to the own view's handler (the view leaves
      // it out), which takes it next cycle (pass_played), as from a tackler.
      const auto hs = d.own.ball_handlers();
      if (hs.size() == 1 && hs.front() != me) d.release_to = hs.front();
    }
    if (!frozen && pass_played(own, d.mine, m, p)) {
      // The cycle after the pass: the passer said it passes to this agent and the ball flies (the
      // passer's said post-kick ball or an own sighting), while this view may still see the passer
      // at the ball. The ball is this agent's: it goes to it (the others yield to the passer's claim
      // until they hear this agent's).
      const TeamAssignment a = assign_team_ball_to(own, m, f, p, me);
      if (const Entry* x = a.of(me); x && x->task == Task::Go2Ball) {
        d.mine = *x;
        d.took_over = TakeOver::PassPlayed;
      }
    }
  } else if (d.mine.task == Task::Go2Ball) {
    // Conflicts on the ball, seen through the simulation.
    for (const auto& e : sim) {
      if (is_ball_handling(e.task) && better_claim(e, d.mine)) {
        const TeamAssignment a = assign_team_excluding_ball(own, m, f, p, me);
        if (const Entry* x = a.of(me)) d.mine = *x;
        d.yielded = true;
        break;
      }
    }
  }
  if (!is_ball_handling(d.mine.task) && own.mode == PlayMode::PlayOn && d.mine.task != Task::GetUnstuck &&
      !frozen && !d.yielded) {
    bool anyone = false;
    for (const auto& e : sim) anyone = anyone || is_ball_handling(e.task);
    // With the claims, the own view's handler not saying so is handled above.
    if (own.claims_on && !d.own.ball_handlers().empty()) anyone = true;
    if (own.claims_on)
      for (const auto& m8 : own.mates)
        anyone = anyone || (m8.unum != me && m8.claim && m8.claim->handling && m8.claim->pass_to != me);
    if (!anyone) {
      for (const auto& a : sim_asg) {
        if (const Entry* x = a.of(me); x && x->task == Task::Go2Ball) {
          d.mine = *x;
          d.took_over = TakeOver::Unhandled;
          break;
        }
      }
    }
  }
  d.team.push_back(d.mine);
  for (auto& e : sim) d.team.push_back(e);
  std::sort(d.team.begin(), d.team.end(), [](const Entry& a, const Entry& b) { return a.unum < b.unum; });
  return d;
}

Coordinator::Coordinator(const FormationSet& formations, predictor::Projector projector,
                         std::optional<predictor::Dynamics> dynamics, CoordParams params, StuckParams stuck,
                         DeadParams dead)
    : formations_(formations),
      projector_(std::move(projector)),
      dynamics_(std::move(dynamics)),
      params_(params),
      stuck_(stuck),
      dead_(dead) {}

TeamDecision Coordinator::decide(const WorldModel& wm, bool comm) {
  const Unum me = wm.unum();
  // 1. Stuck (Δ on the command sent last cycle) and dead teammates.
  if (dynamics_ && sent_state_ && sent_body_ && sent_time_ == wm.time() - 1 &&
      wm.play_mode() == PlayMode::PlayOn) {
    stuck_.update(*dynamics_, *sent_state_, sent_effort_, sent_body_,
                  predictor::MotionState::of(wm.self().state), wm.my_type());
  }
  if (wm.play_mode() != PlayMode::PlayOn) stuck_.reset();
  dead_.update(wm, comm);
  for (Unum u = 1; u <= kMaxPlayers; ++u) {
    const auto iu = static_cast<std::size_t>(u);
    mem_.dead[iu] = u != me && dead_.dead(u);
    if (u == me) {
      mem_.stuck[iu] = stuck_.stuck();
    } else {
      const auto& h = wm.heard(u);
      mem_.stuck[iu] = comm && h && h->say && h->say->stuck && wm.time() - h->time <= 30;
    }
  }
  // The said intents (key features): the teammates' heard ones, and what this agent said itself.
  // A ball handler speaks in every handler slot (speaks_now): a claim older than the last handler
  // slot was not renewed then, so its sender no longer handles the ball (silence withdraws it;
  // its own claim alike, so that both sides drop it in the same cycle).
  const auto withdrawn = [&](int age) { return age >= 1 && handler_slot(wm.time() - 1); };
  for (Unum u = 1; u <= kMaxPlayers; ++u) {
    auto& c = mem_.claim[static_cast<std::size_t>(u)];
    c.reset();
    if (u == me) {
      const int age = static_cast<int>(wm.time() - said_time_) - 1;
      if (comm && said_ && age >= 0 && age <= params_.view.claim_max_age &&
          !(said_->handling && withdrawn(age)))
        c = Claim{age, said_->handling, static_cast<double>(said_->cost), said_->pass_to};
      continue;
    }
    const auto& h = wm.heard(u);
    if (!comm || !h || !h->say || !h->say->intent) continue;
    const int age = static_cast<int>(wm.time() - h->time);
    if (age < 0 || age > params_.view.claim_max_age) continue;
    if (h->say->intent->handling && withdrawn(age)) continue;
    c = Claim{age, h->say->intent->handling, static_cast<double>(h->say->intent->cost),
              h->say->intent->pass_to, h->say->handoff};
  }
  bool restart_began = false;
  if (wm.play_mode() != last_mode_) {
    restart_began = wm.play_mode() == PlayMode::PlayOn && our_restart(last_mode_, wm.side());
    last_mode_ = wm.play_mode();
    mode_start_ = wm.time();
  }
  mem_.setplay_elapsed = static_cast<int>(wm.time() - mode_start_);
  // 2.-4. Views, assignments, own part.
  TeamView own = build_own_view(wm, mem_, params_.view);
  update_restart_kicker(wm, own, restart_began);
  for (Unum u = 1; u <= kMaxPlayers && comm && !own.hearing; ++u) {
    const std::optional<int> age = wm.heard_age(u);
    own.hearing = u != me && age && *age <= params_.view.hearing_window;
  }
  // The said intents resolve ball conflicts only while says arrive: in a breakdown every agent
  // still has its own claim but hears none, and each would keep the ball as the unchallenged
  // incumbent; the mental simulation resolves the conflicts then, as without communication.
  own.claims_on = own.hearing;
  own.silent_yields = silent_yields_;
  std::vector<TeamView> views;
  views.reserve(own.mates.size());
  for (const auto& m : own.mates)
    if (m.unum != me) views.push_back(build_teammate_view(own, wm, m.unum, comm, params_.view));
  const CostModel cm(projector_, wm.sim_params());
  for (auto& v : views) v.silent_yields = silent_yields_;
  TeamDecision d = simulate_team(own, views, cm, formations_, params_);
  last_own_ = std::move(own);  // not used below: kept for claim_after_kick, handoff_after_kick
  silent_yields_ = d.sim_yielded ? silent_yields_ + 1 : 0;
  // The team assignment is next cycle's "current task" of everyone (stability bonus).
  mem_.previous.fill(Task::NoOperation);
  mem_.previous_partner.fill(std::nullopt);
  mem_.previous_target.fill(std::nullopt);
  std::array<int, kMaxPlayers + 1> handling_for{};
  for (const auto& e : d.team)
    if (is_ball_handling(e.task)) {
      const auto i = static_cast<std::size_t>(e.unum);
      const bool skip = params_.takeover_skips_yields && yields_to_standing_claim(last_own_, e.unum);
      handling_for[i] = mem_.handling_for[i] + (skip ? 0 : 1);
    }
  mem_.handling_for = handling_for;
  for (const auto& e : d.team) {
    mem_.previous[static_cast<std::size_t>(e.unum)] = e.task;
    mem_.previous_partner[static_cast<std::size_t>(e.unum)] = e.partner;
    if (e.target) mem_.previous_target[static_cast<std::size_t>(e.unum)] = e.target->pos;
  }
  return d;
}

std::optional<double> Coordinator::claim_after_kick(const WorldModel& wm, const BallState& kicked) const {
  if (last_own_.viewer != wm.unum() || last_own_.time != wm.time() || mem_.restart_kicker == wm.unum())
    return std::nullopt;
  const CostModel cm(projector_, wm.sim_params());
  return coordination::claim_after_kick(last_own_, kicked, wm.server_params().ball_decay, cm, formations_,
                                        params_);
}

std::optional<Unum> Coordinator::handoff_after_kick(const WorldModel& wm, const BallState& kicked,
                                                    bool open_play) const {
  // Our restart kicker: bound by the free-kick rule since its kick, or kicking in our set play now.
  // In play_on (open_play): a shot or clearance that its kicker does not chase, or a tackle.
  const bool restart = mem_.restart_kicker == wm.unum() || our_restart(wm.play_mode(), wm.side());
  const bool open = open_play && params_.open_play_handoff && wm.play_mode() == PlayMode::PlayOn;
  if (last_own_.viewer != wm.unum() || last_own_.time != wm.time() ||
      !((restart && params_.restart_handoff) || open))
    return std::nullopt;
  const CostModel cm(projector_, wm.sim_params());
  return coordination::handoff_after_kick(last_own_, kicked, wm.server_params().ball_decay, cm, formations_,
                                          params_);
}

void Coordinator::update_restart_kicker(const WorldModel& wm, TeamView& own, bool began) {
  // Our restart kick (rcssserver FreeKickRef): the kick that ends our set play binds its kicker,
  // the teammate nearest the ball (by this view) among those that handled it in last cycle's team
  // assignment, until another player touches the ball (seen within touch_dist of it), the play
  // mode changes or restart_max_cycles pass.
  const Unum me = wm.unum();
  if (own.mode != PlayMode::PlayOn) {
    mem_.restart_kicker = 0;
    mem_.restart_left = false;
    return;
  }
  if (began) {
    mem_.restart_kicker = 0;
    mem_.restart_left = false;
    double best = std::numeric_limits<double>::infinity();
    for (const auto& x : own.mates) {
      if (!is_ball_handling(mem_.previous[static_cast<std::size_t>(x.unum)]) || !(x.known || x.unum == me))
        continue;
      if (const double d = x.state.pos.dist(own.ball.pos); d < best) {
        best = d;
        mem_.restart_kicker = x.unum;
      }
    }
  }
  const Unum k = mem_.restart_kicker;
  if (!k || !own.ball_known) return;
  bool touched = wm.time() - mode_start_ > params_.restart_max_cycles;
  for (const auto& e : wm.players()) {
    // A teammate track without a number may be the kicker itself.
    if (e.side == wm.side() && (!e.unum || *e.unum == k)) continue;
    if (e.age <= 1 && e.pos.dist(own.ball.pos) < params_.touch_dist) touched = true;
  }
  if (k != me && wm.self().state.pos.dist(own.ball.pos) < params_.touch_dist) touched = true;
  const Mate* kicker = own.mate(k);
  if (k != me && mem_.restart_left && kicker && kicker_claims_free_ball(*kicker)) touched = true;
  if (touched || !kicker) {
    mem_.restart_kicker = 0;
    mem_.restart_left = false;
    return;
  }
  const CostModel cm(projector_, wm.sim_params());
  const double reach = cm.type_of(*kicker).kickable_area(wm.server_params().ball_size);
  if (kicker->state.pos.dist(own.ball.pos) > reach + (k == me ? 0.0 : 0.2)) mem_.restart_left = true;
  for (auto& x : own.mates)
    if (x.unum == k) x.restart = mem_.restart_left ? RestartKick::Done : RestartKick::Compound;
}

void Coordinator::note_said(const std::optional<SayIntent>& intent, Cycle time) {
  // Silence does not withdraw a claim: it stands (like the teammates' heard ones) until it is
  // claim_max_age old or replaced.
  if (!intent) return;
  said_ = intent;
  said_time_ = time;
}

void Coordinator::note_sent(const WorldModel& wm, const std::optional<BodyCommand>& body) {
  sent_state_ = predictor::MotionState::of(wm.self().state);
  sent_effort_ = wm.self().state.effort;
  sent_body_ = body;
  sent_time_ = wm.time();
}

}  // namespace unison::coordination
