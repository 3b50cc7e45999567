#include "unison/coordination/cost_model.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include "unison/sim/closed_form.hpp"
#include "view_frame.hpp"

namespace unison::coordination {

using predictor::TargetState;

double CostModel::intercept_lower_bound(const Mate& r, const BallState& ball, int horizon) const {
  // No player covers more than player_speed_max per cycle; P stops within stop_tolerance and the
  // search grants kick_bonus for the kickable area, so the P-intercept is at least this n minus it.
  const PlayerType& type = type_of(r);
  const double decay = prm_.server.ball_decay;
  Vec2 bp = ball.pos, bv = ball.vel;
  for (int n = 0; n <= horizon; ++n) {
    if ((r.state.pos.dist(bp) - params_.stop_tolerance) / type.player_speed_max - params_.kick_bonus <= n)
      return n - params_.kick_bonus;
    bp += bv;
    bv *= decay;
  }
  return horizon;
}

double CostModel::move_lower_bound(const Mate& r, const Vec2& target) const {
  return (r.state.pos.dist(target) - params_.stop_tolerance) / type_of(r).player_speed_max;
}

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
  constexpr double kMinPath = 1e-6;  // [m] a shorter path has no direction
  const Vec2 s = m.state.pos;
  const Vec2 d = t.pos - s;
  const double len = d.length();
  if (len < kMinPath || obstacles.empty()) return cycles(m, t);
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
  const auto p_at = [&](int n) {
    const Vec2 bp = sim::ball_position_after(ball, n, decay);
    return std::pair{std::max(0.0, cycles(m, stand_at(bp, bp + (bp - m.state.pos))) - params_.kick_bonus),
                     bp};
  };
  // The cycles tried before bisecting: dense where intercepts are frequent, up to the default horizon.
  static constexpr std::array<int, 19> kSteps{0,  1,  2,  3,  4,  5,  6,  8,  10, 12,
                                              15, 18, 22, 26, 31, 37, 44, 52, 60};
  // Below the physical lower bound P(n) <= n cannot hold (up to the projector's error): start there.
  int lo = std::max(
      -1, static_cast<int>(std::floor(intercept_lower_bound(m, ball, horizon) - params_.bound_margin)) - 1);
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

}  // namespace unison::coordination
