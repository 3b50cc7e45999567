#pragma once
// Match: the server's authoritative game state (time, play mode, teams, ball, players) and the
// actions a referee or the trainer takes on it. The referee rules (referee.hpp) read and change a
// Match; the scheduler steps it with core/sim; sensors and logs read it and drain its events.
//
// Frame: rcssserver's global frame (x to the right goal, y down), metres; see model/state.hpp.

#include <array>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "unison/base/ids.hpp"
#include "unison/base/rng.hpp"
#include "unison/model/params.hpp"
#include "unison/model/play_mode.hpp"
#include "unison/model/state.hpp"
#include "unison/sim/world.hpp"

namespace unison::server {

struct TeamState {
  std::string name;  ///< empty until the first player of the side connected
  int score = 0;
  int pen_score = 0;
  int pen_miss = 0;
};

/// Something the referee (or trainer) said: players hear `(hear T referee MESSAGE)`, the text log
/// gets `T,S<TAB>(referee MESSAGE)`. `mode` is set when the message is a play-mode change (the
/// game log then gets `(playmode T mode)`).
struct RefereeEvent {
  Cycle time = 0;
  int stoppage = 0;
  std::string message;
  std::optional<PlayMode> mode{};
  bool heard = true;  ///< false for a mode only logged (the after-goal mode: players hear goal_l_N)
};

/// A player's disciplinary record (rcssserver Player's card count, foul count and DISCARD bit).
struct Discipline {
  int cards = 0;           ///< 0 none, 1 yellow, 2 red (M_card_count)
  int fouls = 0;           ///< fouls called against the player (M_foul_count)
  bool discarded = false;  ///< taken off the field by a red card or the monitor (DISCARD)
  friend bool operator==(const Discipline&, const Discipline&) = default;
};

class RefereeRule;

class Match {
 public:
  /// `rng` draws the physics noise and the referee's random placements (rcssserver uses its
  /// global generator and drand; one seeded Rng here makes a match reproducible). `types` is the
  /// heterogeneous player-type table (type 0 = default) indexed by PlayerState::type_id.
  Match(const ServerParams& sp, Rng& rng, std::vector<PlayerType> types = {});
  ~Match();
  Match(const Match&) = delete;
  Match& operator=(const Match&) = delete;

  // ---- state ----
  [[nodiscard]] const ServerParams& params() const { return sp_; }
  [[nodiscard]] Cycle time() const { return world_.time; }
  [[nodiscard]] int stoppage() const { return world_.stoppage_time; }  ///< rcssserver's stime
  [[nodiscard]] PlayMode mode() const { return world_.mode; }
  /// The world core/sim steps (ball, players, time, mode).
  [[nodiscard]] const sim::WorldState& world() const { return world_; }
  [[nodiscard]] sim::SimParams sim_params() const { return sim::SimParams{sp_, types_}; }
  [[nodiscard]] const std::vector<PlayerType>& player_types() const { return types_; }
  /// Cycles since the current play mode started (counts stoppage cycles too).
  [[nodiscard]] int mode_age() const { return mode_age_; }
  /// 1 = first half, 2 = second, 3.. = extra halves.
  [[nodiscard]] int half() const { return half_; }
  BallState& ball() { return world_.ball; }
  [[nodiscard]] const BallState& ball() const { return world_.ball; }
  std::vector<PlayerState>& players() { return world_.players; }
  [[nodiscard]] const std::vector<PlayerState>& players() const { return world_.players; }
  PlayerState* player(PlayerId id);
  TeamState& team(Side s) { return teams_[s == Side::Left ? 0 : 1]; }
  [[nodiscard]] const TeamState& team(Side s) const { return teams_[s == Side::Left ? 0 : 1]; }
  /// Number of enabled players of a side.
  [[nodiscard]] int player_count(Side s) const;
  /// Which side kicks off next (Left at the start and in odd halves, as rcssserver).
  [[nodiscard]] Side kick_off_side() const { return kick_off_side_; }
  void set_kick_off_side(Side s) { kick_off_side_ = s; }
  /// The last player that touched (kicked, tackled, caught, collided with) the ball.
  [[nodiscard]] std::optional<PlayerId> last_toucher() const { return last_toucher_; }
  /// The ball position at the start of the current step (to find where it crossed a line).
  [[nodiscard]] Vec2 prev_ball_pos() const { return prev_ball_pos_; }
  /// True once the match is over (time_over has been called).
  [[nodiscard]] bool finished() const { return world_.mode == PlayMode::TimeOver; }
  /// A side's team is "enabled" once a player of it connected (rcssserver Team::enabled: it has
  /// a name); the time referee ends the match with time_up_without_a_team otherwise.
  [[nodiscard]] bool team_enabled(Side s) const { return !team(s).name.empty(); }
  /// The goalie holding the ball (after a legal catch, during its free kick), if any.
  [[nodiscard]] std::optional<PlayerId> ball_catcher() const;
  /// The play mode name a fullstate shows: goalie_catch_ball_l/r while a goalie holds the ball
  /// in its free kick (rcssserver FullStateSenderPlayerV5), the mode's name otherwise.
  [[nodiscard]] std::string_view fullstate_mode_name() const;
  /// The clock the referee's events are stamped with: the world clock, except while the touches
  /// of a step's movement are reported (rcssserver detects those inside incMovableObjects,
  /// before it advances the clock).
  [[nodiscard]] Cycle event_time() const { return event_clock_ ? event_clock_->first : world_.time; }
  [[nodiscard]] int event_stoppage() const {
    return event_clock_ ? event_clock_->second : world_.stoppage_time;
  }

  // ---- adding players (sessions) ----
  /// Adds an enabled player of type 0 placed off the pitch like rcssserver (y = -37, x by unum).
  PlayerState& add_player(PlayerId id, bool goalie);

  // ---- actions of the referee / trainer ----
  /// Changes the play mode and announces it (referee hear + log event). Resets mode_age.
  void change_mode(PlayMode m);
  /// A referee message that is not a play mode ("goal_l_1", "half_time", "time_up").
  void announce(std::string message);
  /// Puts the ball at p with zero velocity.
  void place_ball(Vec2 p);
  /// Scores for `side` and announces goal_<side>_<score>; the mode becomes goal_l/goal_r.
  void award_goal(Side side);
  /// Moves every player of `side` (Neutral: both) out of the circle of `radius` around the ball
  /// (rcssserver's clearPlayersFromBall: pushed radially to radius + player_size + 1e-5, kept
  /// inside the pitch plus its margin, repeated while any was moved). `indirect`: the defenders
  /// of an indirect free kick may stay on their goal line (and are projected onto it).
  void clear_players_from_ball(Side side, double radius, bool indirect = false);
  /// Players beyond the pitch plus its margin are put back on its edge (placePlayersInField).
  void place_players_in_field();
  /// The goalie holds the ball: it stays in front of the goalie until a kick, a placement or a
  /// play-mode change by the referee releases it (Stadium::M_ball_catcher).
  void set_ball_catcher(PlayerId goalie);
  void clear_ball_catcher() { world_.ball_catcher.reset(); }
  /// Before a kick-off: every player into its own half, the non-kicking side also out of the
  /// centre circle (rcssserver placePlayersInTheirField; a player in the wrong half is put at a
  /// random point of its own half, drawn from the match Rng).
  void place_players_in_own_half(Side kicking_side);
  /// Resets the ball to the centre and the mode to kick_off_<side> (Stadium::kickOff).
  void kick_off(Side side);
  /// The kick-off that starts a half (Stadium::kickOff from the auto mode, the monitor or the
  /// trainer's (start)): in normal time (time < half_time * nr_normal_halfs) every enabled player
  /// is first recovered (Player::recoverAll: stamina_max, recovery 1, the type's effort_max, full
  /// stamina capacity), then kick_off(side). A goal's kick-off (GoalRule) does not recover.
  void start_half_kick_off(Side side);
  /// Player::recoverAll for every enabled player (Stadium::recoveryPlayers). Counted in
  /// recoveries() so the server also refills the players' hear capacity.
  void recover_all_players();
  [[nodiscard]] int recoveries() const { return recoveries_; }
  /// Starts the next half: before_kick_off, players into their own half, kick-off side swapped;
  /// the first extra half also restores the players' stamina capacity (Stadium::callHalfTime).
  void begin_next_half();

  // ---- the step ----
  /// Applies a player's main command now through core/sim (rcssserver executes commands as it
  /// parses them) and tells the referee about kicks, tackles, catches and dashes.
  sim::CommandOutcome apply_command(PlayerId id, const BodyCommand& cmd);
  bool apply_command(PlayerId id, const TurnNeck& cmd);
  /// Separates overlapping objects now (rcssserver calls collisions() after a before-kick-off
  /// move and after trainer placements).
  void resolve_collisions();
  /// Takes a player off the field (bye, or a client given up): it no longer moves nor is seen.
  void disable_player(PlayerId id);

  // ---- discipline (v14 fouls and cards) ----
  [[nodiscard]] Discipline discipline(PlayerId id) const;
  [[nodiscard]] bool has_yellow_card(PlayerId id) const { return discipline(id).cards == 1; }
  [[nodiscard]] bool has_red_card(PlayerId id) const { return discipline(id).cards >= 2; }
  /// Stadium::punishFoulPlay: one more foul on an enabled player's record.
  void count_foul(PlayerId id);
  /// Stadium::yellowCard for an enabled player: announces yellow_card_<side>_<unum>; a second
  /// yellow also announces red_card_<side>_<unum> and sends the player off (red_card's effect).
  void yellow_card(PlayerId id);
  /// Stadium::redCard for an enabled player: announces red_card_<side>_<unum>, drops a yellow and
  /// sends the player off (discard_player).
  void red_card(PlayerId id);
  /// Player::discard: an enabled player is disabled (a goalie holding the ball lets it go), put
  /// off the pitch at (-3 unum, -37) for the left side, (3 unum, -37) for the right, without
  /// velocity, and marked discarded; the server closes its client, and a red-carded player may
  /// not reconnect.
  void discard_player(PlayerId id);
  /// The FOUL_CHARGED state bit the game log shows after the last step: set while the player was
  /// charged when the step began (rcssserver clears the bit after writing the show in which the
  /// countdown reached 0, so a foul_cycles 5 charge is shown in 5 shows).
  [[nodiscard]] bool foul_charged_shown(PlayerId id) const;
  /// Player::substitute clears the cards (the DISCARD mark and the foul count stay).
  void clear_cards(PlayerId id);
  /// One Stadium::step after the commands: core/sim's advance (movement, collisions, clock,
  /// stamina), collisions with the ball reported as touches (stamped with the clock before the
  /// step), then the referee rules. A stoppage the referee ends in this step advances the clock
  /// by one (rcssserver: goal_l at 7,0 ... kick_off_r at 7,51, then time 8).
  void step();

  // ---- what a step reports (also called directly by tests and by step()) ----
  void set_prev_ball_pos(Vec2 p) { prev_ball_pos_ = p; }
  /// A player kicked (or tackled) the ball with an acceleration of `accel_r` [m/cycle^2]:
  /// informs the rules (set play taken, free kick fault, offside, back pass).
  void kick_taken(const PlayerState& kicker, double accel_r = 0.0);
  /// A tackle moved the ball with an acceleration of `accel_r` (Stadium::tackleTaken): the
  /// rules take it as a kick, the foul (and shoot-out) referee judges it.
  void tackle_taken(const PlayerState& tackler, double accel_r, bool foul);
  /// A kick (or tackle) that did not reach the ball (offside: an intentional action near it).
  void kick_failed(const PlayerState& kicker);
  /// A player touched the ball without kicking (collision).
  void ball_touched(const PlayerState& p);
  /// The goalie caught the ball: announces goalie_catch_ball_<side> (not in a penalty
  /// shoot-out), the rules decide (free kick, catch fault, back pass), and in the resulting free
  /// kick the goalie holds the ball (Stadium::ballCaught).
  void ball_caught(const PlayerState& goalie);
  /// The catch failed and the ball bounced off the goalie (Stadium::ballPunched).
  void ball_punched(const PlayerState& goalie);
  /// A player dashed (free kick fault detection needs it; so does dashed()).
  void player_dashed(const PlayerState& p);
  /// rcssserver Player::dashed(): the player dashed in this command phase or the previous one
  /// (its dash counter is set to 1 and counted down at every step). The foul judgement uses it.
  [[nodiscard]] bool dashed(PlayerId id) const;

  /// Runs every referee rule once (after the physics of the step), in rcssserver's order.
  void run_referees();

  void add_rule(std::unique_ptr<RefereeRule> rule);
  /// The standard rules for a match with a referee (rcssserver order of registration).
  void add_default_rules();

  /// Events since the last call (announcements and play-mode changes, in order).
  std::vector<RefereeEvent> take_events();
  [[nodiscard]] const std::vector<RefereeEvent>& pending_events() const { return events_; }

  Rng& rng() { return rng_; }

 private:
  void set_mode(PlayMode m);

  ServerParams sp_;
  Rng& rng_;
  std::vector<PlayerType> types_;
  sim::WorldState world_{};
  int mode_age_ = 0;
  int half_ = 1;
  int recoveries_ = 0;  ///< recover_all_players() calls so far
  Side kick_off_side_ = Side::Left;
  std::array<TeamState, 2> teams_{};
  Vec2 prev_ball_pos_{};
  std::optional<PlayerId> last_toucher_{};
  std::vector<std::unique_ptr<RefereeRule>> rules_;
  std::vector<RefereeEvent> events_;
  std::optional<std::pair<Cycle, int>> event_clock_{};
  std::vector<PlayerId> foul_shown_;  ///< charged at the start of the last step
  long steps_ = 0;                    ///< step() calls so far: the command phase a dash belongs to
  /// What the match remembers of each player beyond its PlayerState.
  struct PlayerRecord {
    Discipline discipline{};
    std::optional<long> last_dash{};  ///< the command phase (steps_) of its last dash
  };
  std::array<std::array<PlayerRecord, kMaxPlayers + 1>, 2> records_{};  ///< [left/right][unum]
  /// nullptr for an id that names no player slot (a neutral side, a unum outside 1..11).
  PlayerRecord* record(PlayerId id);
  [[nodiscard]] const PlayerRecord* record(PlayerId id) const;
};

/// The side a sided play mode favours (kick_in_l -> Left); Neutral for play_on etc.
Side mode_side(PlayMode m);

}  // namespace unison::server
