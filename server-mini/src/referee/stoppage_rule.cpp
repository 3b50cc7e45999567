// The 30-cycle stoppages after offside, back pass, catch fault and free kick fault.
#include "unison/server/match.hpp"
#include "unison/server/referee.hpp"

namespace unison::server {

void StoppageRule::analyse(Match& m) {
  const PlayMode mode = m.mode();
  PlayMode next{};
  switch (mode) {
    case PlayMode::OffsideLeft: case PlayMode::OffsideRight:
    case PlayMode::CatchFaultLeft: case PlayMode::CatchFaultRight:
    case PlayMode::FreeKickFaultLeft: case PlayMode::FreeKickFaultRight:
      next = PlayMode::FreeKickLeft;
      break;
    case PlayMode::BackPassLeft: case PlayMode::BackPassRight:
      next = PlayMode::IndFreeKickLeft;
      break;
    default:
      return;
  }
  if (m.mode_age() < kWait) return;
  m.change_mode(sided(next, opposite(mode_side(mode))));
}

}  // namespace unison::server
