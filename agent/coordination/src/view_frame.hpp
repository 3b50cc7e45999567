#pragma once
// The own frame of a team view (x towards the opponent goal) and small geometry on the view.

#include <optional>

#include "unison/coordination/team_view.hpp"
#include "unison/model/pitch.hpp"
#include "unison/predictor/features.hpp"

namespace unison::coordination {

/// Own frame <-> global: multiply by the side sign.
inline double sign_of(Side s) { return s == Side::Right ? -1.0 : 1.0; }
inline Vec2 to_own(const TeamView& v, const Vec2& g) { return g * sign_of(v.side); }
inline Vec2 to_global(const TeamView& v, const Vec2& o) { return o * sign_of(v.side); }
inline Vec2 opp_goal(const TeamView& v) { return to_global(v, {Pitch::kHalfLength, 0.0}); }
inline Vec2 own_goal(const TeamView& v) { return to_global(v, {-Pitch::kHalfLength, 0.0}); }

/// Standing at pos, facing look_at.
inline predictor::TargetState stand_at(const Vec2& pos, const Vec2& look_at) {
  return predictor::TargetState{pos, (look_at - pos).dir(), 0.0};
}

/// [m] The distance of the opponent nearest to p; nullopt without opponents in the view.
inline std::optional<double> nearest_opp_dist(const TeamView& v, const Vec2& p) {
  std::optional<double> d;
  for (const auto& o : v.opps)
    if (const double x = o.pos.dist(p); !d || x < *d) d = x;
  return d;
}

}  // namespace unison::coordination
