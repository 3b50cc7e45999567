#pragma once
// The client protocol versions at which rcssserver 19 changes what it sends, named once for the
// player, trainer and online-coach front ends. Private to server-mini.

#include <vector>

#include "unison/protocol/server_messages.hpp"
#include "unison/server/options.hpp"

namespace unison::server {

/// v7+: (change_player_type ...) messages, the parameter messages after a coach's init.
inline constexpr double kVersionChangePlayerType = 7.0;
/// v8+: (warning message_not_null_terminated), the players' clang versions sent to a coach.
inline constexpr double kVersionNulWarning = 8.0;
/// v18+: a player is always in synch_see mode (Player::initObservationMode) and may change focus.
inline constexpr double kVersionSynchSee = 18.0;
/// v19: the parameter messages in their v19 form (earlier clients get the v18 form).
inline constexpr double kVersionParamsV19 = 19.0;

/// The form of server_param / player_type sent to a client of protocol `version`.
inline int params_version(double version) { return version >= kVersionParamsV19 ? 19 : 18; }

/// server_param, player_param and every player type in the form `version` (params_version() of
/// a client, or kParamsForMonitor), each handed to `send`: what follows an init.
template <typename Send>
void send_parameters(const Options& options, const std::vector<PlayerType>& types, int version, Send&& send) {
  send(protocol::serialize(options.server, version));
  send(protocol::serialize(options.player));
  for (const PlayerType& t : types) send(protocol::serialize(t, version));
}

/// The highest gzip level: a (compression N) above it is illegal, a log compression above it is cut.
inline constexpr long kMaxCompressionLevel = 9;

}  // namespace unison::server
