#pragma once
// What the trainer and the online coaches perceive of a Match (rcssserver visualsendercoach.cpp,
// serializercoachstdv*.cpp, Stadium::ballPosInfo): the global view `(see_global T ...)` sent every
// cycle with (eye on), the `(ok look T ...)` reply, and `(ok check_ball T WHERE)`.
//
// Frame: global (left-team) coordinates, also for the right side's coach. Body and neck angles
// are printed as integers truncated toward zero (rcssserver passes the degrees to an `int`
// parameter); positions with the 6 significant digits of the ostream default.

#include <functional>
#include <optional>
#include <string>
#include <string_view>

#include "unison/base/ids.hpp"
#include "unison/geom/vec2.hpp"
#include "unison/model/params.hpp"
#include "unison/protocol/server_messages.hpp"
#include "unison/server/match.hpp"

namespace unison::server {

/// Where the ball is for (check_ball): rcssserver BallPosInfo.
enum class BallPosition { InField, GoalLeft, GoalRight, OutOfField };

/// rcssserver Stadium::ballPosInfo: inside a goal box (goal_depth deep, goal_width + post radius
/// wide, shifted outwards by ball_size), else inside the pitch grown by ball_size, else out.
BallPosition ball_position(const ServerParams& sp, Vec2 ball);
/// "in_field", "goal_l", "goal_r", "out_of_field".
std::string_view to_string(BallPosition b);

/// The global view of the match for a coach of protocol `version` (7+: see_global / short names).
/// `look` = the trainer's (look) reply, which rcssserver builds with the v8 player serializer
/// (only the "t" tackle marker; see_global of v13+ also marks a kick "k"). Players in connection
/// order, only enabled ones. `pointing` gives a player's pointing direction [deg, global] when
/// its arm points (nullptr: nobody points).
protocol::SeeGlobal make_see_global(const Match& m, bool look, int version,
                                    const std::function<std::optional<double>(PlayerId)>& pointing = {});

/// The whole datagram: `(see_global ...)` / `(ok look ...)` for v7+; the long-name form of
/// protocol versions below 7, `(ok look 14 ((goal r) 52.5 0) ((goal l) -52.5 0) ((ball) 0 0 0 0)
/// ((player TeamA 1) x y body neck vx vy))`, for older coaches.
std::string serialize_global_view(const Match& m, bool look, int version,
                                  const std::function<std::optional<double>(PlayerId)>& pointing = {});

}  // namespace unison::server
