#pragma once
// A player's view cone, as rcssserver defines it: the one definition the server's sensors and
// the agent's world model share.

#include "unison/model/commands.hpp"

namespace unison {

/// rcssserver sees a client in synch_see mode when it sent (synch_see), and always from protocol
/// 18 on (the server switches v18+ clients to it).
constexpr bool synch_see_mode(int protocol_version, bool synch_see_sent) {
  return synch_see_sent || protocol_version >= 18;
}

/// The full view cone [deg] of view width `w`, as rcssserver's Player::change_view sets it from
/// server::visible_angle (90 deg by default): in synch_see mode 2/3, 4/3 and 2 times it (narrow 60,
/// normal 120, wide 180), otherwise half, once and twice it (45, 90, 180).
constexpr double view_cone_deg(ViewWidth w, bool synch_see, double visible_angle) {
  switch (w) {
    case ViewWidth::Narrow: return synch_see ? visible_angle * (2.0 / 3.0) : visible_angle / 2.0;
    case ViewWidth::Normal: return synch_see ? visible_angle * (4.0 / 3.0) : visible_angle;
    case ViewWidth::Wide: return visible_angle * 2.0;
  }
  return visible_angle;
}

}  // namespace unison
