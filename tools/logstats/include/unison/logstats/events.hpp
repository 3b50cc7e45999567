#pragma once
// Ball touches and the events built from them: pure functions over a GameLog.
//
// Touches (loganalyzer3 extraction/get_kick.py, rcgamestats): a player touched the ball when
//  - kick: the show after the command carries rcssserver's KICK bit (0x2) without KICK_FAULT
//    (0x4). rcssserver sets KICK on every executed kick command and adds KICK_FAULT when the ball
//    was not kickable or the play mode forbids kicking (player.cpp Player::kick), and clears both
//    every step (resetState), so one show with KICK and no KICK_FAULT is one real kick.
//  - tackle: TACKLE (0x1000) without TACKLE_FAULT (0x2000): the ball was hit. rcssserver keeps both
//    bits for tackle_cycles steps, so only the show where they appear counts.
//  - catch: the goalie's CATCH (0x10) without CATCH_FAULT (0x20), first show only.
// With an rcl, a touch needs the player's (kick / (tackle / (catch command at the step before the
// show as well (loganalyzer3's rule); without one the state bits alone decide (identical on the
// real-server fixture: the test checks both). Failed attempts are kept as `success = false`.
//
// Events (the rcgamestats event.csv vocabulary) between one touch A and the next touch B:
//  - B by a team-mate of A: Pass A -> B, success.
//  - B by an opponent: Pass A -> B failed, and Interception by B (unless A was a shot: then the
//    Shoot fails and, B being the goalie or a defender, no pass is counted).
//  - B by A himself: Dribble when the ball moved at least kDribbleMinDist between the touches,
//    else MultiTouch (holding and turning the ball).
//  - the play stops before B (a play mode other than play_on): a goal ends a Shoot with success;
//    a goal right after a defender's or the goalie's touch of a shot makes that shot a success;
//    a kick-in / corner / goal kick ends the chain with OutOfBounds; other stops (fouls, offside,
//    time) end it without an event. A set piece that stays in force after its kick (a goal kick
//    until the ball leaves the penalty area) is not a stop.
//  - B in the same step as A: no event for A (rcssserver adds both kicks to the ball in one step);
//    the touches of one step are ordered l1..l11, r1..r11. A step in which both teams touched
//    the ball is contested: it ends A's chain without a pass or interception (a shot still fails
//    there) and starts no event itself (loganalyzer3 makes such a step's possession neutral too).
// A kick is a Shoot when, with the game's ball decay, the ball heads into the opponent goal
// mouth (widened by kShotMouthMargin) and would reach the goal line, from within kShotMaxDist.

#include <cstdint>
#include <string>
#include <vector>

#include "unison/base/ids.hpp"
#include "unison/logstats/game.hpp"

namespace unison::logstats {

enum class TouchKind : std::uint8_t { Kick, Tackle, Catch };

struct Touch {
  TouchKind kind = TouchKind::Kick;
  PlayerId player;
  bool success = true;    ///< false: KICK_FAULT / TACKLE_FAULT / CATCH_FAULT (not a touch of the ball)
  std::size_t frame = 0;  ///< the show that holds the result (the kick bit)
  Cycle time = 0;         ///< time of the step (the show before `frame`): the rcl time of the command
  int stime = 0;
  PlayMode mode = PlayMode::Null;   ///< play mode when the touch was made
  double ball_x = 0, ball_y = 0;    ///< the ball where it was touched (the show before `frame`) [m]
  double ball_vx = 0, ball_vy = 0;  ///< the ball's velocity right after the touch [m/cycle]
};

struct TouchOptions {
  /// Use the rcl commands (true when the GameLog has them); false: state bits only.
  bool use_rcl = true;
};

/// Every touch attempt in time order (successful touches and failed ones).
std::vector<Touch> detect_touches(const GameLog& game, const TouchOptions& options = {});

enum class EventType : std::uint8_t { Pass, Dribble, MultiTouch, Interception, Shoot, OutOfBounds };
std::string_view to_string(EventType t);

/// Pass direction seen from the passer's team (attack direction = front; left as the attacker
/// faces the opponent goal).
enum class Direction : std::uint8_t { Front, Back, Left, Right };
std::string_view to_string(Direction d);

/// One row of the rcgamestats event CSV: Type,Side1,Unum1,Time1,Mode1,X1,Y1,Side2,Unum2,Time2,X2,Y2,Success.
/// End 2 is the receiver / interceptor / the ball when play stopped (side Neutral, unum -1).
struct Event {
  EventType type = EventType::Pass;
  PlayerId from;
  Cycle time1 = 0;
  PlayMode mode1 = PlayMode::Null;
  double x1 = 0, y1 = 0;
  PlayerId to{Side::Neutral, -1};
  Cycle time2 = 0;
  double x2 = 0, y2 = 0;
  bool success = false;
  Direction direction = Direction::Front;  ///< passes: from (x1,y1) to (x2,y2)
};

inline constexpr double kDribbleMinDist = 3.0;   ///< [m] ball travel between own touches for a dribble
inline constexpr double kShotMaxDist = 35.0;     ///< [m] from the goal centre
inline constexpr double kShotMouthMargin = 1.5;  ///< [m] added to each side of the 14.02 m mouth

/// Direction of the move (x1,y1) -> (x2,y2) for a team on `side` (front within +-45 deg).
Direction direction_of(Side side, double x1, double y1, double x2, double y2);
/// Whether a kick from (x,y) with velocity (vx,vy) [m/cycle] is a shot at the goal `side` attacks,
/// the ball slowing by `ball_decay` per cycle (the game's server_param, GameLog::server).
bool is_shot(Side attacker, double x, double y, double vx, double vy,
             double ball_decay = ServerParams{}.ball_decay);

/// The events of the successful touches (see the header comment), in time order.
std::vector<Event> extract_events(const GameLog& game, const std::vector<Touch>& touches);

}  // namespace unison::logstats
