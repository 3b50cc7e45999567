#pragma once
// P(r, a): the neural projector's predicted cycles for a teammate of the view to reach a target
// state (paper eq. 7), around already-assigned targets (eq. 8), and the P-based intercept search
// for go2ball, with the physical lower bounds that let the assignment skip projector calls.

#include <optional>
#include <span>
#include <vector>

#include "unison/coordination/team_view.hpp"
#include "unison/predictor/drive.hpp"
#include "unison/predictor/projector.hpp"
#include "unison/sim/world.hpp"

namespace unison::coordination {

struct CostModelParams {
  /// [m] P's targets count as reached this close (the driver P learnt, drive.hpp).
  double stop_tolerance = predictor::DriveParams{}.pos_tolerance;
  /// [cycles] the ball is kickable from farther than stop_tolerance (kickable area ~1.085 m for
  /// type 0), which P does not know: the intercept search grants this much less.
  double kick_bonus = 1.0;
  /// [cycles] P may predict this much less than the physical lower bounds (its error).
  double bound_margin = 1.5;
};

/// Results of the intercept search are cached per (state, ball) until clear_cache(), because the
/// mental simulation asks the same question in many views.
class CostModel {
 public:
  CostModel(const predictor::Projector& projector, sim::SimParams prm, CostModelParams params = {})
      : projector_(projector), prm_(std::move(prm)), params_(params) {}
  [[nodiscard]] const sim::SimParams& prm() const { return prm_; }
  [[nodiscard]] const CostModelParams& params() const { return params_; }
  [[nodiscard]] const PlayerType& type_of(const Mate& m) const;
  /// [cycles] P from the mate's state to t.
  [[nodiscard]] double cycles(const Mate& m, const predictor::TargetState& t) const;
  /// Eq. 8: when the straight path to t passes closer than `radius` to one of `obstacles` (other
  /// than t itself), the time through the intermediate state beside the nearest such obstacle.
  [[nodiscard]] double cycles_avoiding(const Mate& m, const predictor::TargetState& t,
                                       std::span<const Vec2> obstacles, double radius) const;
  struct Intercept {
    double cycles = 0.0;  ///< [cycles] when the mate can be at the ball
    Vec2 point{};         ///< [m] where
  };
  /// The earliest n (<= horizon) at which P(mate -> ball position after n cycles) <= n.
  [[nodiscard]] std::optional<Intercept> intercept(const Mate& m, const BallState& ball, int horizon) const;
  /// [cycles] Physical lower bounds used to skip projector calls (branch and bound): the earliest
  /// cycle the mate could meet the ball moving at most player_speed_max per cycle, and the cycles
  /// to walk to a target. P is allowed params().bound_margin below them.
  [[nodiscard]] double intercept_lower_bound(const Mate& r, const BallState& ball, int horizon) const;
  [[nodiscard]] double move_lower_bound(const Mate& r, const Vec2& target) const;
  void clear_cache() const { cache_.clear(); }
  [[nodiscard]] long projector_calls() const { return calls_; }

 private:
  struct CacheEntry {
    predictor::MotionState s;
    int type;
    BallState ball;
    std::optional<Intercept> result;
  };
  const predictor::Projector& projector_;
  sim::SimParams prm_;
  CostModelParams params_;
  mutable std::vector<CacheEntry> cache_;
  mutable long calls_ = 0;
};

}  // namespace unison::coordination
