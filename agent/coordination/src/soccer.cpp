#include "unison/coordination/soccer.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include "unison/model/pitch.hpp"
#include "unison/sim/closed_form.hpp"
#include "unison/skills/skills.hpp"

namespace unison::coordination {
namespace {

using predictor::TargetState;

double sign_of(Side s) { return s == Side::Right ? -1.0 : 1.0; }
/// Own frame (x towards the opponent goal) <-> global: multiply by the side sign.
/// [cycles] allowance for the projector predicting less than the physical bound.
constexpr double kBoundMargin = 1.5;
/// [m] has_ball() margin for teammates other than the viewer.
constexpr double kHolderMargin = 0.4;

Vec2 to_own(const TeamView& v, const Vec2& g) { return g * sign_of(v.side); }
Vec2 to_global(const TeamView& v, const Vec2& o) { return o * sign_of(v.side); }
Vec2 clamp_field(Vec2 p, double margin) {
  p.x = std::clamp(p.x, -Pitch::kHalfLength + margin, Pitch::kHalfLength - margin);
  p.y = std::clamp(p.y, -Pitch::kHalfWidth + margin, Pitch::kHalfWidth - margin);
  return p;
}
Vec2 opp_goal(const TeamView& v) { return to_global(v, {Pitch::kHalfLength, 0.0}); }
Vec2 own_goal(const TeamView& v) { return to_global(v, {-Pitch::kHalfLength, 0.0}); }

/// Which side restarts in a set play (kick-offs included); Neutral for play-on and the rest.
Side kicking_side(PlayMode m) {
  for (Side s : {Side::Left, Side::Right}) {
    for (PlayMode left : {PlayMode::KickOffLeft, PlayMode::KickInLeft, PlayMode::FreeKickLeft,
                          PlayMode::CornerKickLeft, PlayMode::GoalKickLeft, PlayMode::IndFreeKickLeft})
      if (m == sided(left, s)) return s;
    // A fault of one side gives the other side the free kick (rcssserver: offside_l -> free_kick_r).
    for (PlayMode left : {PlayMode::OffsideLeft, PlayMode::BackPassLeft, PlayMode::FreeKickFaultLeft,
                          PlayMode::CatchFaultLeft, PlayMode::FoulChargeLeft, PlayMode::FoulPushLeft})
      if (m == sided(left, s)) return opposite(s);
  }
  return Side::Neutral;
}

TargetState stand_at(const Vec2& pos, const Vec2& look_at) {
  return TargetState{pos, (look_at - pos).dir(), 0.0};
}

double nearest_opp_dist(const TeamView& v, const Vec2& p) {
  double d = 1e9;
  for (const auto& o : v.opps) d = std::min(d, o.pos.dist(p));
  return d;
}

bool goal_kick_ours(const TeamView& v) {
  return v.mode == sided(PlayMode::GoalKickLeft, v.side) ||
         (v.mode == sided(PlayMode::FreeKickLeft, v.side) &&
          Pitch::penalty_area(v.side).contains(v.ball.pos) &&
          std::fabs(v.ball.pos.x) > Pitch::kHalfLength - 6.0);
}

/// The offside line in the own frame: the second-last opponent's x, at least the ball's.
double offside_line(const TeamView& v) {
  std::array<double, 2> top{-1e9, -1e9};
  for (const auto& o : v.opps) {
    const double x = to_own(v, o.pos).x;
    if (x > top[0]) {
      top[1] = top[0];
      top[0] = x;
    } else if (x > top[1]) {
      top[1] = x;
    }
  }
  return std::max({top[1], to_own(v, v.ball.pos).x, 0.0});
}

}  // namespace

double intercept_lower_bound(const Mate& r, const BallState& ball, const PlayerType& type, double decay,
                             int horizon) {
  // No player covers more than player_speed_max per cycle; P stops within 0.5 m and the search
  // grants one cycle for the kickable area, so the P-intercept is at least this n minus 1.
  Vec2 bp = ball.pos, bv = ball.vel;
  for (int n = 0; n <= horizon; ++n) {
    if ((r.state.pos.dist(bp) - 0.5) / type.player_speed_max - 1.0 <= n) return n - 1.0;
    bp += bv;
    bv *= decay;
  }
  return horizon;
}

double move_lower_bound(const Mate& r, const Vec2& target, const PlayerType& type) {
  return (r.state.pos.dist(target) - 0.5) / type.player_speed_max;
}

// ------------------------------------------------------------------------------ CostModel

const PlayerType& CostModel::type_of(const Mate& m) const {
  const auto t = static_cast<std::size_t>(m.type_id);
  return t < prm_.types.size() ? prm_.types[t] : prm_.types.front();
}

double CostModel::cycles(const Mate& m, const TargetState& t) const {
  ++calls_;
  return projector_.cycles_to_reach(m.state, t, type_of(m));
}

double CostModel::cycles_avoiding(const Mate& m, const TargetState& t, std::span<const Vec2> obstacles,
                                  double radius) const {
  const Vec2 s = m.state.pos;
  const Vec2 d = t.pos - s;
  const double len = d.length();
  if (len < 1e-6 || obstacles.empty()) return cycles(m, t);
  const Vec2 u = d / len;
  const Vec2 nrm{-u.y, u.x};
  std::optional<std::pair<double, Vec2>> first;  // (distance along, obstacle)
  for (const Vec2& o : obstacles) {
    if (o.dist(t.pos) < radius || o.dist(s) < radius) continue;  // the target itself / already beside it
    const Vec2 rel = o - s;
    const double along = rel.dot(u);
    if (along <= 0.0 || along >= len) continue;
    if (std::fabs(rel.dot(nrm)) >= radius) continue;
    if (!first || along < first->first) first = {along, o};
  }
  if (!first) return cycles(m, t);
  // The intermediate state ζi: beside the obstacle, on the side away from it, facing the target.
  const double lat = (first->second - s).dot(nrm);
  const Vec2 via = first->second - nrm * (lat >= 0.0 ? radius : -radius);
  const TargetState zi{via, (t.pos - via).dir(), 0.0};
  calls_ += 2;
  return projector_.cycles_via(m.state, zi, t, type_of(m));
}

std::optional<CostModel::Intercept> CostModel::intercept(const Mate& m, const BallState& ball,
                                                         int horizon) const {
  for (const auto& c : cache_)
    if (c.type == m.type_id && c.s.pos == m.state.pos && c.s.vel == m.state.vel &&
        c.s.body.rad() == m.state.body.rad() && c.ball.pos == ball.pos && c.ball.vel == ball.vel)
      return c.result;
  const double decay = prm_.server.ball_decay;
  // P reaches a standing target within its 0.5 m tolerance; the ball is kickable from farther
  // (kickable area ~1.085 m for type 0), which the projector does not know: one cycle less.
  const double kick_bonus = 1.0;
  const auto p_at = [&](int n) {
    const Vec2 bp = sim::ball_position_after(ball, n, decay);
    return std::pair{std::max(0.0, cycles(m, stand_at(bp, bp + (bp - m.state.pos))) - kick_bonus), bp};
  };
  static constexpr std::array<int, 19> kSteps{0,  1,  2,  3,  4,  5,  6,  8,  10, 12,
                                              15, 18, 22, 26, 31, 37, 44, 52, 60};
  // Below the physical lower bound P(n) <= n cannot hold (up to the projector's error): start there.
  int lo = std::max(-1, static_cast<int>(std::floor(
                            intercept_lower_bound(m, ball, type_of(m), decay, horizon) - kBoundMargin)) -
                            1);
  std::optional<Intercept> res;
  for (int n : kSteps) {
    if (n > horizon) break;
    if (n <= lo) continue;
    const auto [pc, bp] = p_at(n);
    if (pc <= n) {
      // Bisection between the last failing step and n (f(n) = P(n) - n is nearly monotone).
      int hi = n;
      double hi_p = pc;
      Vec2 hi_bp = bp;
      while (hi - lo > 1) {
        const int mid = (lo + hi) / 2;
        const auto [mp, mbp] = p_at(mid);
        if (mp <= mid) {
          hi = mid;
          hi_p = mp;
          hi_bp = mbp;
        } else {
          lo = mid;
        }
      }
      // The cycle count n, made continuous by P's margin at n (in (n - 1, n]) so that exact
      // ties are rare: the closer P(n) is to n, the later the mate really gets there.
      res = Intercept{hi - 1.0 + (std::max(0.0, hi_p) + 1.0) / (hi + 1.0), hi_bp};
      break;
    }
    lo = n;
  }
  if (!res) {
    // Not within the horizon: after it, at the ball's position then (more than any in-horizon cost).
    const auto [pc, bp] = p_at(horizon);
    res = Intercept{static_cast<double>(horizon) + pc, bp};
  }
  cache_.push_back(CacheEntry{m.state, m.type_id, ball, res});
  return res;
}

// ------------------------------------------------------------------------------ assignment types

const Entry* TeamAssignment::of(Unum u) const {
  for (const auto& e : entries)
    if (e.unum == u) return &e;
  return nullptr;
}

std::vector<Unum> TeamAssignment::ball_handlers() const {
  std::vector<Unum> out;
  for (const auto& e : entries)
    if (is_ball_handling(e.task)) out.push_back(e.unum);
  return out;
}

// ------------------------------------------------------------------------------ situation, F

bool has_ball(const TeamView& v, const Mate& r, const CostModel& m, const CoordParams& p) {
  if (!v.ball_known || r.stuck || r.frozen) return false;
  // The viewer knows exactly; a teammate's position is an estimate (its say is on a 0.2 m grid
  // and a cycle old): a margin so that the others see the holder holding the ball as it does.
  double margin = r.unum == v.viewer ? 0.0 : kHolderMargin;
  // It said last cycle that it is at the ball (cost 0) or passes: all views agree on the holder.
  // Not once the ball flies (a kicked ball is faster than a held one).
  if (r.unum != v.viewer && r.claim && r.claim->age == 0 && r.claim->handling &&
      (r.claim->pass_to || r.claim->cost <= 0.0) && v.ball.vel.length() < p.claim_hold_speed)
    margin = std::max(margin, p.claim_hold_margin);
  // Without a said claim: a teammate that handled the ball last cycle in this view (went to it or
  // held it) holds a slow ball within this view's uncertainty of it (the viewer's ball may be some
  // cycles old while the holder stops it: the receiver of its pass must see it hold the ball).
  if (r.unum != v.viewer && is_ball_handling(r.previous) && v.ball.vel.length() < p.claim_hold_speed)
    margin = std::max(margin, kHolderMargin + std::min(p.holder_sigma_max, v.ball_sigma));
  return r.state.pos.dist(v.ball.pos) <= m.type_of(r).kickable_area(m.prm().server.ball_size) + margin;
}

Phase classify_phase(const TeamView& v, const CostModel& m, const CoordParams& p) {
  if (v.mode != PlayMode::PlayOn) {
    const Side k = kicking_side(v.mode);
    if (k == v.side) return Phase::OurSetPlay;
    return Phase::OppSetPlay;
  }
  if (!v.ball_known) return Phase::Defense;
  double ours = 1e9;
  std::vector<std::pair<double, const Mate*>> order;
  for (const auto& r : v.mates) {
    if (r.stuck || r.frozen) continue;
    if (has_ball(v, r, m, p)) return Phase::Offense;
    order.emplace_back(
        intercept_lower_bound(r, v.ball, m.type_of(r), m.prm().server.ball_decay, p.intercept_horizon) -
            kBoundMargin,
        &r);
  }
  std::sort(order.begin(), order.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  for (const auto& [lb, r] : order) {
    if (lb > ours) break;
    if (const auto ic = m.intercept(*r, v.ball, p.intercept_horizon)) ours = std::min(ours, ic->cycles);
  }
  // The opponents' reach: the earliest n at which an opponent running at top speed after one
  // cycle of acceleration is within the kickable area (their types and bodies are unknown).
  double theirs = 1e9;
  {
    const PlayerType& t0 = m.prm().types.front();
    const double kick = t0.kickable_area(m.prm().server.ball_size);
    const double top = t0.real_speed_max(m.prm().server.max_dash_power);
    Vec2 bp = v.ball.pos, bv = v.ball.vel;
    for (int n = 0; n <= p.intercept_horizon && n < theirs; ++n) {
      for (const auto& o : v.opps)
        if (o.pos.dist(bp) - kick <= std::max(0.0, n - 1.0) * top)
          theirs = std::min(theirs, static_cast<double>(n));
      bp += bv;
      bv *= m.prm().server.ball_decay;
    }
  }
  return ours <= theirs + p.control_margin ? Phase::Offense : Phase::Defense;
}

bool our_restart(PlayMode mode, Side us) { return mode != PlayMode::PlayOn && kicking_side(mode) == us; }

bool feasible_get_unstuck(const Mate& r) { return r.stuck; }

bool feasible_shoot(const TeamView& v, const Mate& r, const CostModel& m, const CoordParams& p) {
  return has_ball(v, r, m, p) && r.state.pos.dist(opp_goal(v)) < p.shoot_dist;
}

std::optional<PassChoice> best_pass(const TeamView& v, const Mate& r, const CostModel& m,
                                    const CoordParams& p) {
  if (!has_ball(v, r, m, p)) return std::nullopt;
  const Vec2 ball = v.ball.pos;
  if (r.unum != v.viewer && r.claim && r.claim->pass_to && r.claim->age == 0) {
    if (const Mate* k = v.mate(*r.claim->pass_to); k && k->unum != r.unum && !k->stuck)
      return PassChoice{k->unum, k->state.pos, 1e6};
  }
  const double holder_x = to_own(v, r.state.pos).x;
  const bool pressed = nearest_opp_dist(v, r.state.pos) < p.pressure_dist;
  // The score of k as a receiver when it passes every test with `slack` [m] to spare (a negative
  // slack relaxes them), else nothing.
  const auto score_of = [&](const Mate& k, double slack) -> std::optional<double> {
    if (k.unum == r.unum || k.stuck || k.goalie || !k.known || k.sigma > p.receiver_max_sigma) return {};
    const double dist = k.state.pos.dist(ball);
    if (dist < p.pass_min + slack || dist > p.pass_max - slack) return {};
    const double kx = to_own(v, k.state.pos).x;
    if (!(kx >= holder_x + p.pass_gain + slack || (pressed && kx >= holder_x - p.pass_back_max + slack)))
      return {};
    const double free = nearest_opp_dist(v, k.state.pos);
    if (free < p.receiver_free + slack) return {};
    const Vec2 dir = (k.state.pos - ball) / dist;
    for (const auto& o : v.opps) {
      const Vec2 rel = o.pos - ball;
      const double along = rel.dot(dir);
      if (along < 0.0 || along > dist + 1.0) continue;
      if (std::fabs(rel.cross(dir)) < p.lane_width + slack + p.lane_growth * along) return {};
    }
    double score = kx - 0.1 * dist + 0.3 * std::min(8.0, free);
    // Keep the receiver chosen last cycle (so that the receiver's receive_pass stays valid).
    if (r.previous == Task::Pass2Player && r.previous_partner == k.unum) score += 3.0;
    // ... and the one it said (the receiver heard it and waits for this pass).
    if (r.claim && r.claim->pass_to == k.unum) score += 8.0;
    return score;
  };
  std::optional<PassChoice> best;
  if (r.unum != v.viewer) {
    // A teammate's pass as this view predicts it: its best candidate.
    for (const auto& k : v.mates)
      if (const auto sc = score_of(k, 0.0); sc && (!best || *sc > best->score))
        best = PassChoice{k.unum, k.state.pos, *sc};  // ties: lower unum
    return best;
  }
  // The viewer's own pass: a clear choice (see pass_silent_margin).
  const double slack = v.hearing ? 0.0 : p.pass_silent_slack;
  const double margin = v.hearing ? p.pass_heard_margin : p.pass_silent_margin;
  for (const auto& k : v.mates)
    if (const auto sc = score_of(k, slack); sc && (!best || *sc > best->score))
      best = PassChoice{k.unum, k.state.pos, *sc};
  if (!best || margin <= 0.0) return best;
  for (const auto& k : v.mates) {
    if (k.unum == best->receiver) continue;
    if (const auto sc = score_of(k, -slack); sc && *sc > best->score - margin) return std::nullopt;
  }
  return best;
}

bool feasible_dribble(const TeamView& v, const Mate& r, const CostModel& m, const CoordParams& p) {
  if (!has_ball(v, r, m, p)) return false;
  const Angle forward = (opp_goal(v) - r.state.pos).dir();
  for (const auto& o : v.opps) {
    if (o.pos.dist(r.state.pos) < p.dribble_space &&
        std::fabs(((o.pos - r.state.pos).dir() - forward).deg()) < p.dribble_cone)
      return false;
  }
  return true;
}

bool feasible_clear(const TeamView& v, const Mate& r, const CostModel& m) { return has_ball(v, r, m); }

bool feasible_go2ball(const TeamView& v, const Mate& r, bool ball_action_assigned, Phase phase,
                      std::optional<Vec2> meet_point) {
  if (r.stuck || !v.ball_known || ball_action_assigned) return false;
  if (phase == Phase::OppSetPlay) return false;
  if (phase == Phase::OurSetPlay) return goal_kick_ours(v) ? r.goalie : !r.goalie;
  if (r.goalie) return meet_point && Pitch::penalty_area(v.side).contains(*meet_point);
  return true;
}

bool feasible_goalie(const Mate& r) { return r.goalie && !r.stuck; }
bool feasible_field_task(const Mate& r) { return !r.goalie && !r.stuck; }

// ------------------------------------------------------------------------------ priorities

Vec2 home_of(const TeamView& v, const Mate& r, Phase phase, const FormationSet& f) {
  Situation s = Situation::Normal;
  switch (phase) {
    case Phase::Offense: s = Situation::Offense; break;
    case Phase::Defense: s = Situation::Defense; break;
    case Phase::OurSetPlay: s = Situation::SetplayOur; break;
    case Phase::OppSetPlay: s = Situation::SetplayOpp; break;
  }
  const Vec2 ball_own = clamp_field(to_own(v, v.ball.pos), 0.0);
  Vec2 home = to_global(v, f.get(s).home_position(r.unum, ball_own));
  if (phase == Phase::OppSetPlay) {
    // Keep the set-play distance (9.15 m + margin) from the ball.
    const Vec2 off = home - v.ball.pos;
    if (off.length() < 9.65)
      home = v.ball.pos + (off.length() > 1e-6 ? off : own_goal(v) - v.ball.pos).with_length(9.65);
    home = clamp_field(home, -3.0);
  }
  return home;
}

std::vector<Slot> priority_list(const TeamView& v, Phase phase, const CostModel& m, const CoordParams& p) {
  std::vector<Slot> s;
  for (const auto& r : v.mates)
    if (r.stuck) s.push_back({Task::GetUnstuck, 0, std::nullopt});
  const int n = static_cast<int>(v.mates.size());
  const auto add_n = [&](Task t, int k) {
    for (int i = 0; i < k; ++i) s.push_back({t, i, std::nullopt});
  };
  const Vec2 ball_own = to_own(v, v.ball.pos);
  switch (phase) {
    case Phase::Offense: {
      for (Task t : {Task::Shoot2Goal, Task::Pass2Player, Task::Dribble, Task::ClearBall, Task::Go2Ball,
                     Task::ReceivePass})
        s.push_back({t, 0, std::nullopt});
      const double line = offside_line(v) - 1.0;
      for (int i = 0; i < p.offer_count; ++i) {
        const double side = (i % 2 == 0 ? 1.0 : -1.0) * p.offer_side * (1.0 + i / 2);
        Vec2 o{std::min(ball_own.x + p.offer_ahead, line), ball_own.y + side};
        if (std::fabs(o.y) > Pitch::kHalfWidth - 4.0)
          o.y = ball_own.y - side * 0.8;  // mirrored inside the field
        o = to_global(v, clamp_field(o, 4.0));
        s.push_back({Task::Offer4Pass, i, stand_at(o, v.ball.pos)});
      }
      break;
    }
    case Phase::Defense: {
      s.push_back({Task::Go2Ball, 0, std::nullopt});
      const Vec2 b2 = sim::ball_position_after(v.ball, 2, m.prm().server.ball_decay);
      const Vec2 blk = clamp_field(b2 + (own_goal(v) - b2).with_length(p.block_dist), 1.0);
      s.push_back({Task::Block, 0, stand_at(blk, v.ball.pos)});
      // Mark the opponents in our half nearest to our goal, but not the one at the ball.
      std::vector<const Opponent*> cand;
      const Opponent* at_ball = nullptr;
      for (const auto& o : v.opps)
        if (!at_ball || o.pos.dist(v.ball.pos) < at_ball->pos.dist(v.ball.pos)) at_ball = &o;
      for (const auto& o : v.opps)
        if (&o != at_ball && !o.goalie && to_own(v, o.pos).x < 10.0) cand.push_back(&o);
      std::sort(cand.begin(), cand.end(), [&](const Opponent* a, const Opponent* b) {
        return a->pos.dist(own_goal(v)) < b->pos.dist(own_goal(v));
      });
      for (int i = 0; i < p.mark_count && i < static_cast<int>(cand.size()); ++i) {
        const Vec2 o = cand[static_cast<std::size_t>(i)]->pos;
        const Vec2 mk = o + (own_goal(v) - o).with_length(p.mark_dist);
        s.push_back({Task::Mark, i, stand_at(mk, v.ball.pos)});
      }
      break;
    }
    case Phase::OurSetPlay: {
      s.push_back({Task::Go2Ball, 0, std::nullopt});
      for (int i = 0; i < p.offer_count; ++i) {
        const double side = (i % 2 == 0 ? 1.0 : -1.0) * p.offer_side;
        Vec2 o{ball_own.x + p.offer_ahead, ball_own.y + side};
        if (std::fabs(o.y) > Pitch::kHalfWidth - 4.0) o.y = ball_own.y - side * 0.8;
        o = to_global(v, clamp_field(o, 4.0));
        // Set plays: the offer point stays outside the 9.15 m circle the opponents keep.
        s.push_back({Task::Offer4Pass, i, stand_at(o, v.ball.pos)});
      }
      break;
    }
    case Phase::OppSetPlay: add_n(Task::SetPlay, n); break;
  }
  if (phase != Phase::OppSetPlay) add_n(Task::GoHome, n);
  s.push_back({Task::Goalie, 0, std::nullopt});
  return s;
}

// ------------------------------------------------------------------------------ the assignment

namespace {

struct Evaluator {
  const TeamView& v;
  const CostModel& m;
  const FormationSet& f;
  const CoordParams& p;
  Phase phase;
  std::vector<Slot> slots;
  std::optional<Unum> excluded{};
  std::optional<Unum> only{};  ///< when set, ball handling is feasible for this mate alone
  // Per-slot results of the robot it went to (filled as the greedy proceeds).
  std::vector<std::optional<Unum>> partner;
  std::vector<std::optional<TargetState>> target;
  // Per (robot, slot) evaluation of the current query.
  std::optional<Unum> q_partner{};
  std::optional<TargetState> q_target{};
  std::vector<char> holder;                               // per robot: has the ball in this view
  std::vector<std::optional<CostModel::Intercept>> icpt;  // per robot: lazily computed
  std::vector<char> icpt_done;
  std::vector<std::optional<PassChoice>> pass;  // per robot
  std::vector<char> pass_done;
  std::vector<TargetState> home_target;  // per robot: gohome / set_play target and cost
  std::vector<double> home_cost;
  std::vector<char> home_done;

  Evaluator(const TeamView& v_, const CostModel& m_, const FormationSet& f_, const CoordParams& p_, Phase ph)
      : v(v_), m(m_), f(f_), p(p_), phase(ph), slots(priority_list(v_, ph, m_, p_)) {
    partner.resize(slots.size());
    target.resize(slots.size());
    for (const auto& r : v.mates) holder.push_back(has_ball(v, r, m, p) ? 1 : 0);
    icpt.resize(v.mates.size());
    icpt_done.assign(v.mates.size(), 0);
    pass.resize(v.mates.size());
    pass_done.assign(v.mates.size(), 0);
    home_target.resize(v.mates.size());
    home_cost.assign(v.mates.size(), 0.0);
    home_done.assign(v.mates.size(), 0);
  }

  // (Judging every player with its body towards the ball, so that a view's exact own body and its
  // guessed teammates' bodies do not make each of two equal chasers find the other faster, was
  // measured over 16 games, seeds 1-16: exactly one on the ball 98.03 -> 97.98%, paired -0.04 +-
  // 0.24; declined:j_view_other 228 -> 193 and both_new 274 -> 246 cycles, but restart 161 -> 241;
  // a class varies by about 35 cycles between 16-game blocks of the same code.)
  const std::optional<CostModel::Intercept>& intercept_of(int r) {
    const auto i = static_cast<std::size_t>(r);
    if (!icpt_done[i]) {
      icpt[i] = m.intercept(v.mates[i], v.ball, p.intercept_horizon);
      icpt_done[i] = 1;
    }
    return icpt[i];
  }
  const std::optional<PassChoice>& pass_of(int r) {
    const auto i = static_cast<std::size_t>(r);
    if (!pass_done[i]) {
      pass[i] = best_pass(v, v.mates[i], m, p);
      pass_done[i] = 1;
    }
    return pass[i];
  }

  std::vector<Vec2> assigned_targets(const std::vector<int>& robot_of_slot, int upto) const {
    std::vector<Vec2> out;
    for (int a = 0; a < upto; ++a)
      if (robot_of_slot[static_cast<std::size_t>(a)] >= 0 && target[static_cast<std::size_t>(a)])
        out.push_back(target[static_cast<std::size_t>(a)]->pos);
    return out;
  }

  double bonus(const Mate& r, Task t) const {
    if (r.previous != t) return 0.0;
    return is_ball_handling(t) || t == Task::ReceivePass ? p.stability_bonus : p.home_stability_bonus;
  }

  /// A lower bound of cost(r, a) for the branch and bound of greedy_assign_bounded.
  double lower_bound(int ri, int a) const {
    const Mate& r = v.mates[static_cast<std::size_t>(ri)];
    const Slot& s = slots[static_cast<std::size_t>(a)];
    if (r.stuck && s.task != Task::GetUnstuck) return kInfeasible;
    const PlayerType& type = m.type_of(r);
    constexpr double kNone = -kInfeasible;
    switch (s.task) {
      case Task::Go2Ball:
        return intercept_lower_bound(r, v.ball, type, m.prm().server.ball_decay, p.intercept_horizon) -
               kBoundMargin - bonus(r, s.task);
      case Task::Offer4Pass:
      case Task::Block:
      case Task::Mark:
        if (!s.target || !feasible_field_task(r)) return kInfeasible;
        return move_lower_bound(r, s.target->pos, type) - kBoundMargin - bonus(r, s.task);
      default: return kNone;
    }
  }

  /// c(r, a) of eq. 5 given the assignment of the higher-priority slots; sets q_partner/q_target.
  double cost(int ri, int a, const std::vector<int>& robot_of_slot) {
    q_partner.reset();
    q_target.reset();
    const Mate& r = v.mates[static_cast<std::size_t>(ri)];
    const Slot& s = slots[static_cast<std::size_t>(a)];
    if (r.frozen) return kInfeasible;  // a tackling robot can do nothing: no_operation
    if (s.task == Task::GetUnstuck) return feasible_get_unstuck(r) ? 0.0 : kInfeasible;
    if (r.stuck) return kInfeasible;  // F(r, a) = false for all a but get_unstuck
    // Only one robot plays the ball: a ball action already given makes the others infeasible.
    bool ball_assigned = false;
    for (int b = 0; b < a; ++b)
      if (robot_of_slot[static_cast<std::size_t>(b)] >= 0 &&
          needs_ball(slots[static_cast<std::size_t>(b)].task))
        ball_assigned = true;
    // Our restart kicker may not touch the ball again once it left it (free_kick_fault), nor run
    // to it while it is still at its foot (a dash ends the compound kick).
    const bool barred = excluded == r.unum || (only && *only != r.unum) || r.restart == RestartKick::Done;
    const bool holds = holder[static_cast<std::size_t>(ri)] != 0 && !barred && !ball_assigned;
    // A teammate that said it passes does not shoot, dribble or clear in this view.
    const bool said_pass = r.unum != v.viewer && r.claim && r.claim->pass_to && r.claim->age == 0;
    const auto at_ball = [&] {
      q_target = stand_at(v.ball.pos, opp_goal(v));
      return std::max(0.0, m.cycles(r, *q_target) - bonus(r, s.task));
    };
    double c = kInfeasible;
    switch (s.task) {
      case Task::Shoot2Goal:
        if (holds && !said_pass && feasible_shoot(v, r, m, p)) c = at_ball();
        break;
      case Task::Pass2Player:
        if (holds) {
          if (const auto& pc = pass_of(ri)) {
            c = at_ball();
            q_partner = pc->receiver;
            q_target = stand_at(pc->point, pc->point + (pc->point - v.ball.pos));  // where the ball goes
          }
        }
        break;
      case Task::Dribble:
        if (holds && !said_pass && feasible_dribble(v, r, m, p)) {
          c = at_ball();
          const Vec2 ahead =
              to_global(v, clamp_field(to_own(v, r.state.pos) + Vec2{p.dribble_step, 0.0}, 2.0));
          q_target = stand_at(ahead, opp_goal(v));
        }
        break;
      case Task::ClearBall:
        if (holds && !said_pass && feasible_clear(v, r, m)) c = at_ball();
        break;
      case Task::Go2Ball: {
        if (barred || r.restart != RestartKick::None) break;
        const auto& ic = intercept_of(ri);
        if (!ic || !feasible_go2ball(v, r, ball_assigned, phase, ic->point)) break;
        q_target = stand_at(ic->point, opp_goal(v));
        c = std::max(0.0, ic->cycles - bonus(r, s.task));
        break;
      }
      case Task::ReceivePass: {
        // Feasible only for the receiver the assigned passer chose.
        for (int b = 0; b < a; ++b) {
          if (slots[static_cast<std::size_t>(b)].task != Task::Pass2Player) continue;
          const int passer = robot_of_slot[static_cast<std::size_t>(b)];
          if (passer < 0 || partner[static_cast<std::size_t>(b)] != r.unum) continue;
          q_partner = v.mates[static_cast<std::size_t>(passer)].unum;
          q_target = stand_at(r.state.pos, v.ball.pos);
          c = std::max(0.0,
                       m.cycles_avoiding(r, *q_target, assigned_targets(robot_of_slot, a), p.detour_radius) -
                           bonus(r, s.task));
        }
        break;
      }
      case Task::Offer4Pass:
      case Task::Block:
      case Task::Mark:
        if (feasible_field_task(r) && s.target) {
          q_target = s.target;
          c = m.cycles_avoiding(r, *q_target, assigned_targets(robot_of_slot, a), p.detour_radius);
          c = std::max(0.0, c - bonus(r, s.task));
        }
        break;
      case Task::GoHome:
      case Task::SetPlay:
        if (feasible_field_task(r)) {
          // Every gohome slot means "r to its own home": the cost of r is the same for all of
          // them, so it is computed once, around the targets of the actions before the first
          // gohome slot (the gohome targets are the robots' own homes, which do not meet).
          const auto i = static_cast<std::size_t>(ri);
          if (!home_done[i]) {
            int first = a;
            while (first > 0 && (slots[static_cast<std::size_t>(first - 1)].task == s.task)) --first;
            home_target[i] = stand_at(home_of(v, r, phase, f), v.ball.pos);
            home_cost[i] =
                m.cycles_avoiding(r, home_target[i], assigned_targets(robot_of_slot, first), p.detour_radius);
            home_done[i] = 1;
          }
          q_target = home_target[i];
          c = std::max(0.0, home_cost[i] - bonus(r, s.task));
        }
        break;
      case Task::Goalie:
        if (feasible_goalie(r)) {
          q_target = stand_at(skills::goalie_position(v.ball.pos, v.side), v.ball.pos);
          c = m.cycles(r, *q_target);
        }
        break;
      case Task::NoOperation:
      case Task::GetUnstuck: break;
    }
    return c;
  }
};

TeamAssignment run(const TeamView& v_in, const CostModel& m, const FormationSet& f, const CoordParams& p,
                   std::optional<Unum> excluded, std::optional<Unum> only = std::nullopt) {
  // Teammates never observed are believed at their formation home, standing, facing the ball.
  TeamView v = v_in;
  for (auto& r : v.mates) {
    if (r.known) continue;
    r.state.pos = home_of(v, r, Phase::Offense, f);
    r.state.vel = {};
    r.state.body = (v.ball.pos - r.state.pos).dir();
  }
  Phase phase = classify_phase(v, m, p);
  // Our set play: once the kicker holds the ball and the others had time to position, the
  // kicker plays the offense list's ball actions (the restart kick).
  if (phase == Phase::OurSetPlay && v.setplay_elapsed >= p.setplay_wait) {
    for (const auto& r : v.mates)
      if (has_ball(v, r, m, p) && (!goal_kick_ours(v) || r.goalie)) phase = Phase::Offense;
  }
  Evaluator ev(v, m, f, p, phase);
  ev.excluded = excluded;
  ev.only = only;
  const int nr = static_cast<int>(v.mates.size());
  const int ns = static_cast<int>(ev.slots.size());
  TeamAssignment out;
  out.phase = phase;
  AssignResult res;
  if (p.method == Method::Greedy) {
    // The callback is asked (r, a) for every idle r at slot a, then the winner's partner/target
    // are recorded by re-evaluating it (cheap: cached intercepts and passes).
    int last_slot = -1;
    const auto cost_fn = [&](int r, int a, const std::vector<int>& ros) {
      if (a != last_slot && last_slot >= 0) {
        const int w = ros[static_cast<std::size_t>(last_slot)];
        if (w >= 0) {
          ev.cost(w, last_slot, ros);
          ev.partner[static_cast<std::size_t>(last_slot)] = ev.q_partner;
          ev.target[static_cast<std::size_t>(last_slot)] = ev.q_target;
        }
      }
      last_slot = a;
      return ev.cost(r, a, ros);
    };
    // Near ties on go2ball: last cycle's ball handler, then the lower number (assignment.hpp).
    const auto window = [&](int a, double least) {
      return ev.slots[static_cast<std::size_t>(a)].task == Task::Go2Ball
                 ? p.go2ball_tie_cycles + p.go2ball_tie_share * std::max(least, 0.0)
                 : 0.0;
    };
    const auto preference = [&](int r, int /*a*/) {
      return is_ball_handling(v.mates[static_cast<std::size_t>(r)].previous) ? 0 : 1;
    };
    res = greedy_assign_bounded(
        nr, ns, cost_fn, [&](int r, int a) { return ev.lower_bound(r, a); }, window, preference);
    // The last evaluated slot's winner.
    if (last_slot >= 0 && res.robot_of_slot[static_cast<std::size_t>(last_slot)] >= 0) {
      std::vector<int> ros = res.robot_of_slot;
      const int w = ros[static_cast<std::size_t>(last_slot)];
      ev.cost(w, last_slot, ros);
      ev.partner[static_cast<std::size_t>(last_slot)] = ev.q_partner;
      ev.target[static_cast<std::size_t>(last_slot)] = ev.q_target;
    }
  } else {
    // Eq. 1: the full matrix with each slot evaluated given nothing assigned, except that
    // receive_pass follows the pass the best holder would play.
    std::vector<int> none(static_cast<std::size_t>(ns), -1);
    for (int a = 0; a < ns; ++a) {
      if (ev.slots[static_cast<std::size_t>(a)].task != Task::Pass2Player) continue;
      for (int r = 0; r < nr; ++r) {
        if (std::isfinite(ev.cost(r, a, none))) {
          none[static_cast<std::size_t>(a)] = r;
          ev.partner[static_cast<std::size_t>(a)] = ev.q_partner;
          break;
        }
      }
    }
    std::vector<std::vector<double>> mat(static_cast<std::size_t>(nr),
                                         std::vector<double>(static_cast<std::size_t>(ns)));
    for (int r = 0; r < nr; ++r)
      for (int a = 0; a < ns; ++a)
        mat[static_cast<std::size_t>(r)][static_cast<std::size_t>(a)] = ev.cost(r, a, none);
    res = optimal_assign(mat);
    for (int a = 0; a < ns; ++a) {
      const int w = res.robot_of_slot[static_cast<std::size_t>(a)];
      if (w < 0) continue;
      ev.cost(w, a, none);
      ev.partner[static_cast<std::size_t>(a)] = ev.q_partner;
      ev.target[static_cast<std::size_t>(a)] = ev.q_target;
    }
  }
  out.total = res.total;
  for (int r = 0; r < nr; ++r) {
    Entry e;
    e.unum = v.mates[static_cast<std::size_t>(r)].unum;
    const int a = res.slot_of_robot[static_cast<std::size_t>(r)];
    if (a >= 0) {
      e.task = ev.slots[static_cast<std::size_t>(a)].task;
      e.partner = ev.partner[static_cast<std::size_t>(a)];
      e.target = ev.target[static_cast<std::size_t>(a)];
      e.cost = res.cost_of_robot[static_cast<std::size_t>(r)];
    }
    out.entries.push_back(e);
  }
  return out;
}

}  // namespace

TeamAssignment assign_team(const TeamView& v, const CostModel& m, const FormationSet& f,
                           const CoordParams& p) {
  return run(v, m, f, p, std::nullopt);
}

TeamAssignment assign_team_excluding_ball(const TeamView& v, const CostModel& m, const FormationSet& f,
                                          const CoordParams& p, Unum excluded) {
  return run(v, m, f, p, excluded);
}

TeamAssignment assign_team_ball_to(const TeamView& v, const CostModel& m, const FormationSet& f,
                                   const CoordParams& p, Unum only) {
  return run(v, m, f, p, std::nullopt, only);
}

}  // namespace unison::coordination
