#pragma once
// World-model error: what the players believed (their decision logs) against the ground truth of
// the rcg, per team and protocol version.
//
// A decision record of cycle t describes the sensation of cycle t, i.e. the state rcssserver wrote
// in the show of time t (the show follows the step that produced the state the sensors report).
// Only play_on records are compared (then every cycle has exactly one show; in stoppages several
// shows share one time and the match would be ambiguous). Compared:
//  - self position |est - true| [m] and body angle |est - true| [deg, wrapped to 0..180];
//  - ball position and velocity [m], [m/cycle] when the player saw the ball in the last 3 cycles
//    (`ball.age <= 3`; older estimates are a prediction, not perception). A record whose ball has
//    no velocity (librcsc did not trust it) counts for the position only (ball_seen_no_vel).
//    The velocity also for the records whose player was within its type's ball_vel_far_length of
//    the ball (ball_vel_near; the rcg's player_type, else rcssserver's default 20 m): the see
//    reports the ball's dist_chg / dir_chg only that close; beyond it a velocity is inferred from
//    positions and teammates' says.
//  - the floor of the ball-velocity error (ball_vel_floor): the part of it that no estimator of
//    rcssserver's information could avoid. A record whose player was beyond ball_vel_far_length at
//    a time whose step ended with a touch of the ball (kick, tackle, catch) by an opponent, or by a
//    teammate beyond audio_cut_dist of it: a say heard at t was said at t-1, before that touch,
//    and only the toucher itself could have said the touch (and not an opponent's), so the best
//    belief a say can give is decay * v(t-1); the player's own see of t gives only the ball's
//    position, its distance log-quantised (quantize_step q = 0.1: +-q/2 = +-5%), so the new
//    velocity from it, even with the ball's earlier position exact, is off by decay * q/4 (2.5%)
//    of the distance on average. decay, q and audio_cut_dist are the rcg's server_param. The floor of the
//    record is the smaller of the two (chosen knowing the truth: a lower bound), 0 for every other record;
//    its mean is over the ball_vel records.
// librcsc debug-server logs (debug_client_log.hpp) have no play mode: their records are compared
// when the rcg show is play_on and librcsc's stopped counter is 0; they form their own groups.

#include <cstddef>
#include <iosfwd>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "unison/logstats/decision_log.hpp"
#include "unison/logstats/game.hpp"

namespace unison::logstats {

/// Sample statistics of absolute errors.
struct ErrorSummary {
  std::size_t n = 0;
  double mean = 0, p95 = 0, max = 0;
};
/// n, mean, 95th percentile (nearest rank) and maximum of `values` (reordered).
ErrorSummary summarize_errors(std::vector<double>& values);

struct WmErrorGroup {
  std::string team;
  Side side = Side::Neutral;
  std::string version;  ///< "18", "19" or "unknown" (the decision log has no `version`)
  DecisionSource source = DecisionSource::DecisionLog;
  std::size_t records = 0;  ///< play_on records compared
  ErrorSummary self_pos, body, ball_pos, ball_vel;
  ErrorSummary ball_vel_near;        ///< ball_vel of the records whose player was within ball_vel_far_length
  std::size_t ball_seen_no_vel = 0;  ///< in ball_pos but not in ball_vel: no velocity in the log
  double ball_vel_floor = 0;         ///< mean over the ball_vel records of each one's floor [m/cycle]
  std::size_t ball_vel_floor_records = 0;  ///< ball_vel records with a non-zero floor
};

inline constexpr int kBallSeenMaxAge = 3;  ///< [cycles]

/// One group per (team side, version, source) that has decision logs, left team first.
std::vector<WmErrorGroup> world_model_error(const GameLog& game, const std::vector<DecisionLog>& logs);

nlohmann::json to_json(const std::vector<WmErrorGroup>& groups);
void write_wm_report(std::ostream& out, const std::vector<WmErrorGroup>& groups);

}  // namespace unison::logstats
