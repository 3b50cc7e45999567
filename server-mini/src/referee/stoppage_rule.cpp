// The 30-cycle stoppages after a back pass, a catch fault and a free kick fault (CatchRef's and
// FreeKickRef's analyse halves). Offside has its own (OffsideRule).
#include "unison/model/pitch.hpp"
#include "unison/server/match.hpp"
#include "unison/server/referee.hpp"

namespace unison::server {
namespace {

/// The free kick that follows a stoppage (for the side that did not offend).
std::optional<PlayMode> follow_up(PlayMode m) {
  switch (m) {
    case PlayMode::BackPassLeft:
    case PlayMode::BackPassRight: return PlayMode::IndFreeKickLeft;
    case PlayMode::CatchFaultLeft:
    case PlayMode::CatchFaultRight:
    case PlayMode::FreeKickFaultLeft:
    case PlayMode::FreeKickFaultRight: return PlayMode::FreeKickLeft;
    default: return std::nullopt;
  }
}

}  // namespace

void StoppageRule::mode_changed(Match&, PlayMode pm) {
  if (follow_up(pm)) count_ = 0;
}

void StoppageRule::analyse(Match& m) {
  const PlayMode mode = m.mode();
  const auto next = follow_up(mode);
  if (!next) return;
  const Side offender = mode_side(mode);
  ++count_;
  if (count_ > StoppageTiming::kWait - StoppageTiming::kClearTime) {
    // clearPlayersFromBall during a back pass keeps the goal-area distance and lets defenders
    // stand on the goal line (indirect); the others clear the centre-circle radius.
    const bool back_pass = mode == PlayMode::BackPassLeft || mode == PlayMode::BackPassRight;
    m.clear_players_from_ball(
        offender, back_pass ? Pitch::kGoalAreaLength : ServerParams::kKickOffClearDistance, back_pass);
  }
  if (count_ > StoppageTiming::kWait) m.change_mode(sided(*next, opposite(offender)));
}

}  // namespace unison::server
