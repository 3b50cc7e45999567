#pragma once
// The rcssserver pitch: its geometry and every landmark a player can see.
//
// Frame: rcssserver's global frame (x towards the right goal, y DOWN, so "t"op = negative y),
// metres. The landmark names and positions are rcssserver 19's defaults (LandmarkReader::
// loadDefaults() in landmarkreader.cpp, used when no landmark file is read): the 55 objects of
// its flag list, which include the two goals "(g l)"/"(g r)", plus the 4 lines of field.cpp.
// The goal-post flags "f g l t" etc. sit on the goal mouth at y = +-7.01 (rcssserver's
// GOAL_MOUTH constant, i.e. half of the default goal_width 14.02; they do NOT follow a changed
// server::goal_width). Positions are the same for both teams: a right-side player receives the
// same names and, working in its own (mirrored) frame, negates both coordinates.

#include <array>
#include <cstdint>
#include <optional>
#include <span>
#include <string_view>

#include "unison/base/ids.hpp"
#include "unison/geom/shapes.hpp"
#include "unison/model/params.hpp"

namespace unison {

enum class LandmarkKind : std::uint8_t {
  Flag,  ///< "(f ...)": a point
  Goal,  ///< "(g l)", "(g r)": the goal centre, a point; rcssserver counts them among the flags
  Line,  ///< "(l l|r|t|b)": a touch/goal line
};

/// Index into landmarks(): flags and goals 0..54 (kNumFlags), lines 55..58.
using LandmarkId = std::uint8_t;

struct Landmark {
  /// The name as it appears inside the object's parentheses in a `see` message, e.g. "f p r b",
  /// "g l", "l b" (the long form "(flag p r b)" of old protocols is not used by protocol >= 7).
  std::string_view name;
  LandmarkKind kind = LandmarkKind::Flag;
  /// Flags and goals: the position [m, global frame]. Lines: the point of the line on the
  /// pitch's centre axis ((-52.5,0) for "l l", (0,-34) for "l t", ...); see line_segment().
  Vec2 pos{};
};

inline constexpr int kNumFlags = 55;  ///< flags incl. the 2 goals, as rcssserver counts them
inline constexpr int kNumLines = 4;
inline constexpr int kNumLandmarks = kNumFlags + kNumLines;

/// All landmarks: the 55 flags (goals included) first, then the 4 lines "l l", "l r", "l t", "l b".
std::span<const Landmark, kNumLandmarks> landmarks();
/// The 55 flags and goals.
std::span<const Landmark, kNumFlags> flags();
/// The 4 lines.
std::span<const Landmark, kNumLines> lines();

/// The landmark with this see-name: "f c", "f l t 30", "g r", "l b" (surrounding parentheses,
/// as in "(f c)", are accepted too). nullopt for anything else, including the unidentified
/// far-away objects "F", "G", "L" of rcssserver. O(log n) over a sorted name table, no allocation.
std::optional<LandmarkId> find_landmark(std::string_view name);
inline const Landmark& landmark(LandmarkId id) { return landmarks()[id]; }

/// The segment a line landmark covers [m, global frame]: the goal lines run y in [-34, 34],
/// the touch lines x in [-52.5, 52.5] (the ranges rcssserver's sendLine() accepts).
Segment line_segment(const Landmark& line);

/// The pitch geometry of rcssserver, global frame [m]. The constants come from ServerParams
/// (rcssserver's serverparam.cpp), the goal width from the server params at run time.
struct Pitch {
  static constexpr double kHalfLength = ServerParams::kPitchLength / 2.0;  ///< 52.5
  static constexpr double kHalfWidth = ServerParams::kPitchWidth / 2.0;    ///< 34
  /// The unmarked strip around the pitch a player may stand on [m]; the outer flags sit on it.
  static constexpr double kMargin = ServerParams::kPitchMargin;
  static constexpr double kPenaltyAreaLength = ServerParams::kPenaltyAreaLength;          ///< 16.5
  static constexpr double kPenaltyAreaHalfWidth = ServerParams::kPenaltyAreaWidth / 2.0;  ///< 20.16
  static constexpr double kGoalAreaLength = ServerParams::kGoalAreaLength;                ///< 5.5
  static constexpr double kGoalAreaHalfWidth = ServerParams::kGoalAreaWidth / 2.0;        ///< 9.16
  static constexpr double kGoalDepth = ServerParams::kGoalDepth;                          ///< 2.44
  static constexpr double kCenterCircleR = ServerParams::kCenterCircleR;                  ///< 9.15
  static constexpr double kPenaltySpotDist = ServerParams::kPenaltySpotDist;  ///< from the goal line, 11
  static constexpr double kCornerArcR = ServerParams::kCornerArcR;            ///< 1
  static constexpr double kGoalPostRadius = ServerParams::kGoalPostRadius;    ///< 0.06

  /// The pitch inside the touch and goal lines.
  static Rect field() { return {{-kHalfLength, -kHalfWidth}, {kHalfLength, kHalfWidth}}; }
  /// The pitch plus its margin: where rcssserver keeps the players (placePlayersInField).
  static Rect field_with_margin() {
    return {{-kHalfLength - kMargin, -kHalfWidth - kMargin}, {kHalfLength + kMargin, kHalfWidth + kMargin}};
  }
  /// The penalty area of the goal on `side` (Left: x in [-52.5, -36]).
  static Rect penalty_area(Side side);
  /// The goal area of the goal on `side` (Left: x in [-52.5, -47]).
  static Rect goal_area(Side side);
  static Circle center_circle() { return {{0.0, 0.0}, kCenterCircleR}; }
  /// The centre of the goal line of `side`'s goal: (-52.5, 0) for Left.
  static Vec2 goal_center(Side side) { return {side == Side::Right ? kHalfLength : -kHalfLength, 0.0}; }
  static Vec2 penalty_spot(Side side) {
    const double s = side == Side::Right ? 1.0 : -1.0;
    return {s * (kHalfLength - kPenaltySpotDist), 0.0};
  }
  /// Where rcssserver puts the ball for a corner kick, by the corner nearest `ball` (the point
  /// where it went out): ckick_margin inside both lines.
  static Vec2 corner_kick_spot(Vec2 ball, double ckick_margin) {
    return {(ball.x < 0 ? -1.0 : 1.0) * (kHalfLength - ckick_margin),
            (ball.y < 0 ? -1.0 : 1.0) * (kHalfWidth - ckick_margin)};
  }
  /// Where rcssserver puts the ball for a goal kick: the goal area's front corner on `ball`'s side.
  static Vec2 goal_kick_spot(Vec2 ball) {
    return {(ball.x < 0 ? -1.0 : 1.0) * (kHalfLength - kGoalAreaLength),
            (ball.y < 0 ? -1.0 : 1.0) * kGoalAreaHalfWidth};
  }
  /// The goal mouth of `side`'s goal on the goal line, top post end to bottom post end [m].
  static Segment goal_mouth(Side side, const ServerParams& sp);
  /// The 4 goal posts as rcssserver collides with them (object.cpp nearestPost()): circles of
  /// radius goal_post_radius centred just inside the goal line and outside the mouth,
  /// (+-(52.5 - r), +-(goal_width/2 + r)). Order: left top, left bottom, right top, right bottom.
  static std::array<Circle, 4> goal_posts(const ServerParams& sp);
};

/// `p` [m, either frame: the pitch is symmetric] clamped into the pitch shrunk by `margin` on every
/// side (a negative margin lets it lie that far outside the lines).
Vec2 clamp_to_field(Vec2 p, double margin = 0.0);

}  // namespace unison
