#include "unison/coordination/task.hpp"

namespace unison::coordination {

bool needs_ball(Task t) {
  return t == Task::Shoot2Goal || t == Task::Pass2Player || t == Task::Dribble || t == Task::ClearBall;
}

std::string_view phase_name(Phase p) {
  switch (p) {
    case Phase::Offense: return "offense";
    case Phase::Defense: return "defense";
    case Phase::OurSetPlay: return "our_set_play";
    case Phase::OppSetPlay: return "opp_set_play";
  }
  return "offense";
}

}  // namespace unison::coordination
