#pragma once
// Play-mode helpers from one team's point of view, and the skills' context from a world model.

#include "unison/model/pitch.hpp"
#include "unison/model/play_mode.hpp"
#include "unison/skills/skills.hpp"
#include "unison/worldmodel/world_model.hpp"

namespace unison {

/// Set plays that restart with one team kicking (kick-off excluded).
bool is_set_play_of(PlayMode m, Side side);
bool is_kick_off_of(PlayMode m, Side side);
/// before_kick_off and the after-goal modes: players may (move).
bool is_move_mode(PlayMode m);

/// The skills' view of the world model's self and ball estimates.
skills::SkillContext skill_context(const WorldModel& wm);

/// Own-frame <-> global: multiply by the side sign (both coordinates, see formation.hpp).
inline Vec2 own_to_global(const Vec2& p, Side side) { return side == Side::Right ? -1.0 * p : p; }
inline Vec2 global_to_own(const Vec2& p, Side side) { return own_to_global(p, side); }
/// The centre of the goal `us` attacks [m, global] (as own_to_global writes it: y = -0 for Right).
inline Vec2 opponent_goal(Side us) { return own_to_global({Pitch::kHalfLength, 0.0}, us); }

/// Plain distance: is this player the closest to `point` [m, global] of the teammates it believes
/// in (seen at most `max_age` cycles ago)?
bool closest_teammate_to(const WorldModel& wm, const Vec2& point, int max_age);

}  // namespace unison
