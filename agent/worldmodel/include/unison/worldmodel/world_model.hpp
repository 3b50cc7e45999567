#pragma once
// WorldModel: one player's belief about the match, fed by the typed server messages.
//
// Frame: everything is kept in rcssserver's GLOBAL frame (the left team's view, x towards the
// right goal, y down), as core/model's state structs; a right-side player's landmark names are
// mirrored by the server, so the localization works in the player's own frame and converts.
//
// Per cycle the server sends sense_body, [fullstate], [hear], [see], think (SPEC §0.1). The model:
//  * on sense_body: moves every estimate one step with core/sim (self with the command sent last
//    cycle, ball with the decay model, players with their decayed velocity), then takes the
//    measured speed, neck, stamina, effort and capacity of the body sensor;
//  * on see: localizes (localize(), seeded with the predicted pose), fuses the seen ball (position
//    and, from dist_chg/dir_chg, velocity) with the prediction by their variances, and matches
//    the seen players to the tracked ones (partial identities: team and number only when close);
//  * on hear: referee play modes and goals, teammates' say messages (say_codec.hpp) with their age;
//  * on fullstate: keeps it as ground truth for tests only (never used for the estimates).
// Confidence: every estimate carries the cycles since it was last observed (age) and a 1-sigma
// position uncertainty [m] that grows while it is predicted.

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "unison/base/ids.hpp"
#include "unison/model/commands.hpp"
#include "unison/model/params.hpp"
#include "unison/model/play_mode.hpp"
#include "unison/model/state.hpp"
#include "unison/protocol/server_messages.hpp"
#include "unison/sim/world.hpp"
#include "unison/worldmodel/localization.hpp"
#include "unison/worldmodel/say_codec.hpp"

namespace unison {

struct WorldModelConfig {
  LocalizationParams localization{};
  int protocol_version = 18;            ///< the client's protocol (selects the see noise model)
  bool gaussian_see = false;            ///< the client sent (gaussian_see): Gaussian landmark noise
  double self_pos_sigma_growth = 0.05;  ///< [m/cycle] dead-reckoning uncertainty added per step
  double self_head_sigma_growth = 2.0;  ///< [deg/cycle] body uncertainty added per step (turn noise)
  /// [cycles] at most this many steps are predicted for the cycles a sense_body skipped: beyond
  /// that the dead reckoning is worthless and the next see relocalizes anyway.
  int max_predict_steps = 10;
  // ---- localization: the seed, the relocalization test and the fix's floors
  /// [m] the seed's position sigma is at least this (no overconfident prior)
  double seed_pos_sigma_min = 0.05;
  double seed_head_sigma_min = 1.0;  ///< [deg] the seed's head sigma is at least this
  /// [1] more than 1 in this many flags outliers: the seeded fix is inconsistent
  int relocalize_outlier_ratio = 3;
  /// [1] chi2 per residual block beyond this (3 sigma): inconsistent
  double relocalize_chi2_per_residual = 9.0;
  /// [m] a fix's position sigma is at least this (the solver's is optimistic)
  double fix_pos_sigma_min = 0.02;
  double fix_head_sigma_min = 0.2;      ///< [deg] a fix's head sigma is at least this
  double ball_vel_sigma_growth = 0.01;  ///< [m/cycle per cycle] ball velocity uncertainty added per step
  double ball_pos_sigma_growth = 0.02;  ///< [m/cycle] ball position uncertainty added per predicted step
  double kick_reach = 1.3;              ///< [m] a tracked player this close to the ball may kick it
  int kick_track_max_age = 3;           ///< [cycles] only a player seen this recently counts as near the ball
  double kick_vel_sigma = 0.5;          ///< [m/cycle] velocity uncertainty added per step then
  /// The kick's velocity change enters the move of the same step (rcssserver applies a kick's
  /// acceleration before moving the ball), so it is added like ball_rand, correlated with the
  /// position; off: added to the velocity after the move (the old rule). Also for our own kick.
  /// Replays (3 games): ball vel mean -0.001..-0.002 m/cycle, pos -0.002..-0.003 m.
  bool kick_noise_before_move = true;
  /// Mahalanobis^2 beyond which a sighting means the ball was kicked. A false alarm only widens
  /// the covariance (the soft reset keeps what the earlier sightings say), a missed kick keeps a
  /// wrong velocity: 8 (2 dof, ~2 % false alarms) with kick_reset_sigma 1.0 measured better than
  /// 16 / 2.0 in replays (unison-wmreplay, 3 games: ball vel mean -0.010 m/cycle, pos -0.018 m).
  double ball_gate_chi2 = 8.0;
  /// [m/cycle] 1-sigma per axis of the unseen kick once a sighting shows one: the kicks of a
  /// match change the velocity by ~1.4 m/cycle on average (|dv| over the rcg), ~1.0 per axis.
  double kick_reset_sigma = 1.0;
  double own_kick_sigma_rate = 0.15;  ///< [1] velocity 1-sigma of our own kick, per m/cycle of its effect
  /// [m/cycle] plus this: kick_rand and our relative ball position's error
  double own_kick_sigma_base = 0.03;
  /// [cycles] a ball predicted at most this long since the last information may have been kicked
  /// meanwhile (soft reset); older, an inconsistent sighting restarts the estimate.
  int soft_reset_max_cycles = 3;
  /// [1] sigmas of the sighting beyond the ball's reach that still soft-reset
  double soft_reset_sigmas = 3.0;
  double ball_reset_vel_sigma = 1.0;  ///< [m/cycle] velocity 1-sigma of a restart without a measured velocity
  /// A ball estimate inside the view cone but unseen is wrong: within this distance [m] its
  /// position sigma grows to unseen_ball_pos_sigma [m], and it is dropped after
  /// unseen_ball_forget_age [cycles] unseen.
  double unseen_ball_dist = 30.0;
  double unseen_ball_pos_sigma = 5.0;
  int unseen_ball_forget_age = 3;
  /// [deg] "inside the view cone" keeps this far from its edge (our head's error)
  double view_edge_margin = 5.0;
  /// Seen with the kick (or tackle) marker within seen_kicker_dist + seen_kicker_dist_rate * (ball
  /// distance) [m] of the seen ball, a player kicked it in the last step (the rate: seen distances' error).
  double seen_kicker_dist = 2.5, seen_kicker_dist_rate = 0.05;
  /// [1] the focus point counts as at the head (one quantisation error, not two) while the focus
  /// distance to the ball is within this fraction of the ball's distance.
  double focus_at_head_rel = 0.05;
  /// [1] the quantisation interval informs the distance only when it shrinks the predicted
  /// radial variance below this fraction of it.
  double interval_var_ratio = 0.999;
  double self_vel_sigma = 0.01;   ///< [m/cycle] our measured speed's error (sense_body speed in 0.01 steps)
  int ball_forget_cycles = 60;    ///< [cycles] the ball estimate is dropped after this long unseen
  int player_forget_cycles = 40;  ///< [cycles] a tracked player unseen this long is dropped
  double player_gate = 2.5;       ///< [m] association gate (+ player_gate_growth per cycle of age)
  /// [m/cycle] how far a track may have moved per cycle of age (a little over player_speed_max
  /// 1.05): widens the association gate and the duplicate radius.
  double player_gate_growth = 1.1;
  /// [1] the gate grows by this fraction of the seen distance (its error)
  double player_gate_dist_rate = 0.05;
  double player_sigma_growth = 0.4;  ///< [m/cycle] a tracked player's position uncertainty added per step
  /// 1-sigma of a seen player: base + rate * (its distance) [m] (+ ours): the distance quantisation.
  double player_seen_sigma_base = 0.1, player_seen_sigma_rate = 0.03;
  /// A track seen again after 1..player_vel_max_age cycles without dist_chg takes its velocity
  /// from the displacement, times player_vel_gain [1] (damped: the positions are noisy).
  int player_vel_max_age = 3;
  double player_vel_gain = 0.4;
  double unseen_drop_dist =
      25.0;  ///< [m] a track inside the view cone closer than this but not seen is dropped
  /// [m] a track this much inside visible_distance (seen all around) but not seen is dropped.
  double visible_distance_margin = 0.5;
  /// [m] an anonymous track this near an identified one is its duplicate (+ growth)
  double duplicate_dist = 2.0;
  int heard_forget_cycles = 50;  ///< [cycles] heard teammate information older than this is ignored
  /// 1-sigma of a heard ball: base + rate * (speaker's distance to it) [m] and [m/cycle]: the
  /// speaker's own error grows with that distance (plus the say grid, 0.2 m / 0.1 m/cycle). The
  /// speaker says its filtered estimate, not one raw sighting: rate 0.01 (a third of a raw
  /// sighting's ~3 %) measured better than 0.03 in replays (unison-wmreplay, 3 games: ball pos
  /// mean -0.017..-0.023 m, vel -0.003..-0.004 m/cycle; 0.005 and 0.015 within 0.001 of it).
  double heard_pos_sigma_base = 0.1, heard_pos_sigma_rate = 0.01;
  double heard_vel_sigma_base = 0.06, heard_vel_sigma_rate = 0.006;
  /// [m] 1-sigma of a speaker's said position (the say grid and its own error)
  double heard_player_sigma = 0.3;
  /// A heard ball inconsistent with our own sighting of last cycle does not replace ours when we
  /// measured the velocity then (dist_chg) or are nearer the ball than the speaker, unless the
  /// speaker is at the ball (its kicker). Off: the more certain position wins (the old rule).
  bool heard_defers_to_own = true;
  /// An inconsistent heard ball also replaces ours when the speaker was this many times nearer
  /// the ball than we are (0: only by the position sigmas): our variance does not know of a kick
  /// we did not see, the nearer speaker more likely saw it. 1.2 measured better than 0 in
  /// replays (3 games: ball vel mean -0.003..-0.004 m/cycle, pos -0.009 m; 1.0 and 2.0 within 0.001).
  double heard_nearer_factor = 1.2;
  /// A sighting inconsistent with an estimate taken from a say is folded in as an unseen kick
  /// since that say (as after our own sightings) instead of restarting with zero velocity.
  bool soft_reset_after_heard = true;
  /// The referee's announcement of a stoppage stops the ball (rcssserver places it, at rest) and
  /// puts it where the mode says: the centre, the corner or goal-kick spot, the touch line.
  /// Without it an estimate seen last in flight flies on through the set play.
  bool ball_stops_with_play = true;
  double placed_ball_sigma = 0.1;       ///< [m] 1-sigma of a ball placed for the kick-off (at the centre)
  double placed_ball_vel_sigma = 0.01;  ///< [m/cycle] 1-sigma of a placed ball's velocity (at rest)
};

/// The 1-sigma of an estimate that knows nothing, which the uncertainties grow up to: a position
/// [m] (beyond the pitch), a direction [deg] (any), a ball velocity [m/cycle] (beyond ball_speed_max).
inline constexpr double kUnknownPosSigma = 100.0;
inline constexpr double kUnknownDirSigma = 180.0;
inline constexpr double kUnknownBallVelSigma = 10.0;

/// Our own state: core/model's PlayerState (global pos/vel/body, neck relative to body, stamina).
struct SelfEstimate {
  PlayerState state{};
  double pos_sigma = kUnknownPosSigma;   ///< [m]
  double head_sigma = kUnknownDirSigma;  ///< [deg]
  bool localized = false;                ///< at least one successful localization
  Cycle last_fix = -1;                   ///< time of the last successful localization
  int fix_flags = 0;                     ///< flags used by the last fix
  ViewWidth view_width = ViewWidth::Normal;
  ViewQuality view_quality = ViewQuality::High;
  std::optional<double> focus_dist{};  ///< v18 focus point [m, deg relative to the head]
  double focus_dir = 0.0;
  bool collided = false;   ///< sense_body collision of the last step
  int tackle_expires = 0;  ///< [cycles] still frozen by a tackle
  int catch_count = 0;
  int kick_count = 0;
  [[nodiscard]] Angle head() const { return state.body + state.neck; }
};

struct BallEstimate {
  BallState state{};  ///< [m, m/cycle, global]
  bool known = false;
  int pos_age = 1000;    ///< [cycles] since the ball was last SEEN (a heard ball does not reset it)
  int vel_age = 1000;    ///< [cycles] since its velocity was last measured (seen dist_chg/dir_chg)
  int heard_age = 1000;  ///< [cycles] since a teammate's say last updated the estimate
  double pos_sigma = kUnknownPosSigma;      ///< [m] 1-sigma: sqrt of the mean of the position variances
  double vel_sigma = kUnknownBallVelSigma;  ///< [m/cycle] 1-sigma: sqrt of the mean of the velocity variances
  /// Full Kalman covariance of the state (px, py, vx, vy), row-major 4x4:
  /// [m^2], [m^2/cycle], [m^2/cycle^2]. The scalar cov_* below are its per-axis means.
  std::array<double, 16> cov{};
  double cov_pp = kUnknownPosSigma * kUnknownPosSigma, cov_pv = 0.0,
         cov_vv = kUnknownBallVelSigma * kUnknownBallVelSigma;
  Cycle seen_time = -1;
  std::optional<double> seen_dist{};  ///< [m] distance at the last sighting
  bool from_heard = false;            ///< the last update came from a teammate's say
  int resets = 0;                     ///< sightings inconsistent with the prediction (kicks, collisions)
  /// min(pos_age, heard_age): cycles since any fresh information (seen or heard).
  [[nodiscard]] int info_age() const { return pos_age < heard_age ? pos_age : heard_age; }
};

struct PlayerEstimate {
  Side side = Side::Neutral;  ///< Neutral: team not (yet) identified
  std::optional<Unum> unum{};
  bool goalie = false;
  Vec2 pos{};                   ///< [m, global]
  Vec2 vel{};                   ///< [m/cycle]
  std::optional<Angle> body{};  ///< global body direction when seen close enough
  int age = 0;                  ///< [cycles] since last seen (or heard)
  Cycle last_seen = -1;
  double pos_sigma = 1.0;  ///< [m]
  bool kicking = false;    ///< `k` marker
  bool tackling = false;   ///< `t` marker
  bool heard = false;      ///< last update from a say
};

/// What a teammate said, with when we heard it.
struct HeardTeammate {
  Unum unum = 0;
  Cycle time = -1;
  std::optional<double> dir{};  ///< [deg] direction of the speaker relative to our head
  std::string text{};
  std::optional<TeamSay> say{};  ///< decoded, when it is one of ours
};

/// Counters a caller can print or log.
struct WorldModelStats {
  int sense_bodies = 0, sees = 0, hears = 0, fullstates = 0;
  int localizations = 0, localization_failures = 0;
  int relocalizations = 0;  ///< sees solved a second time without the seed (the seeded fix was inconsistent)
  int players_created = 0, players_dropped = 0;
  int heard_says = 0;
};

class WorldModel {
 public:
  explicit WorldModel(WorldModelConfig config = {});

  // ---- identity and parameters (from the init reply and the parameter messages)
  void set_team_name(std::string name) { team_name_ = std::move(name); }
  void set_identity(Side side, Unum unum, bool goalie);
  void set_server_params(const ServerParams& sp) { server_ = sp; }
  void set_player_type(const PlayerType& t);
  /// Teammate's/our type change `(change_player_type U T)`.
  void set_player_type_of(Unum unum, int type_id);

  // ---- sensors. Each returns false (and changes nothing) for messages it cannot use.
  /// Any server message: dispatches to the handlers below and to the parameter/init messages.
  bool update(const protocol::ServerMessage& msg);
  void on_init(const protocol::InitReply& init);
  void on_sense_body(const protocol::SenseBody& sb);
  void on_see(const protocol::See& see);
  void on_hear(const protocol::Hear& hear);
  void on_fullstate(const protocol::Fullstate& fs);
  /// What we sent this cycle (applied by the next sense_body's prediction step).
  void on_commands_sent(const std::optional<BodyCommand>& body, const std::optional<TurnNeck>& neck);

  // ---- beliefs
  [[nodiscard]] Cycle time() const { return time_; }
  [[nodiscard]] Side side() const { return side_; }
  [[nodiscard]] Unum unum() const { return unum_; }
  [[nodiscard]] bool goalie() const { return goalie_; }
  [[nodiscard]] const std::string& team_name() const { return team_name_; }
  [[nodiscard]] PlayMode play_mode() const { return mode_; }
  [[nodiscard]] int our_score() const { return side_ == Side::Right ? score_r_ : score_l_; }
  [[nodiscard]] int opp_score() const { return side_ == Side::Right ? score_l_ : score_r_; }
  [[nodiscard]] const SelfEstimate& self() const { return self_; }
  [[nodiscard]] const BallEstimate& ball() const { return ball_; }
  [[nodiscard]] const std::vector<PlayerEstimate>& players() const { return players_; }
  /// Heard information of teammate unum (index 1..11), if any.
  [[nodiscard]] const std::optional<HeardTeammate>& heard(Unum unum) const;
  [[nodiscard]] std::optional<int> heard_age(Unum unum) const;  ///< [cycles]; none when never heard
  [[nodiscard]] const ServerParams& server_params() const { return server_; }
  [[nodiscard]] const std::vector<PlayerType>& player_types() const { return types_; }
  [[nodiscard]] const PlayerType& my_type() const;
  [[nodiscard]] int type_of(Unum teammate) const { return our_types_.at(static_cast<std::size_t>(teammate)); }
  [[nodiscard]] sim::SimParams sim_params() const { return {server_, types_}; }
  [[nodiscard]] const std::optional<protocol::Fullstate>& ground_truth() const { return truth_; }
  [[nodiscard]] const WorldModelStats& stats() const { return stats_; }
  [[nodiscard]] const WorldModelConfig& config() const { return config_; }
  [[nodiscard]] const std::optional<LocalizationResult>& last_localization() const { return last_loc_; }
  /// +1 left, -1 right: own-frame = global * sign.
  [[nodiscard]] double side_sign() const { return side_ == Side::Right ? -1.0 : 1.0; }

 private:
  void predict_step();
  void set_play_mode(PlayMode m);
  void update_self_from_sense_body(const protocol::SenseBody& sb);
  void localize_from_see(const protocol::See& see);
  void update_ball_from_see(const protocol::See& see);
  void update_players_from_see(const protocol::See& see);
  void drop_unseen_in_view(const std::vector<bool>& matched);
  [[nodiscard]] Vec2 seen_to_global(double dist, double dir) const;

  WorldModelConfig config_;
  ServerParams server_{};
  std::vector<PlayerType> types_;
  std::array<int, kMaxPlayers + 1> our_types_{};
  std::string team_name_;
  Side side_ = Side::Left;
  Unum unum_ = 0;
  bool goalie_ = false;
  Cycle time_ = -1;
  PlayMode mode_ = PlayMode::BeforeKickOff;
  int score_l_ = 0, score_r_ = 0;

  SelfEstimate self_{};
  BallEstimate ball_{};
  std::vector<PlayerEstimate> players_;
  std::array<std::optional<HeardTeammate>, kMaxPlayers + 1> heard_{};
  std::optional<protocol::Fullstate> truth_{};
  std::optional<LocalizationResult> last_loc_{};
  std::optional<BodyCommand> last_body_{};
  std::optional<TurnNeck> last_neck_{};
  std::optional<protocol::SenseBody> last_sense_{};
  WorldModelStats stats_{};
};

}  // namespace unison
