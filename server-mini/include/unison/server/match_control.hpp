#pragma once
// What the front ends (players' commands, trainer, online coach, monitor) ask of the whole
// server: the operations that touch several of its parts at once. Server implements it, the
// parts borrow it. The parts of server-mini borrow it.

#include "unison/base/ids.hpp"

namespace unison::server {

class MatchControl {
 public:
  /// Drains the Match's events to the logs, the trainer and coaches (at once) and the players
  /// (at once when `immediate`: a trainer's or monitor's change; else with the next sensors).
  virtual void publish_events(bool immediate) = 0;
  /// Team::assignPlayerTypes at the first kick-off (Stadium::kickOff at time 0).
  virtual void assign_types_at_kick_off() = 0;
  /// Stadium::substitute: `id` becomes player type `type`, and every client is told.
  virtual void substitute(PlayerId id, int type) = 0;
  /// One Match step with everything that follows it (hearing, faults, logs, monitors).
  virtual void step() = 0;

 protected:
  ~MatchControl() = default;
};

}  // namespace unison::server
