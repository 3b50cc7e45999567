#pragma once
// What the parts of the Server share about its sockets: the counters of what was dropped or
// refused, the communication-breakdown windows, and the factory of per-client sockets.

#include <cstdint>
#include <functional>
#include <memory>

#include "unison/base/expected.hpp"
#include "unison/base/ids.hpp"
#include "unison/net/transport.hpp"

namespace unison::server {

/// Counters of what the server dropped or refused (the per-cycle loop never throws).
struct ServerStats {
  std::uint64_t datagrams = 0;               ///< datagrams received on any socket
  std::uint64_t dropped_oversized = 0;       ///< longer than mini::max_datagram: dropped unread
  std::uint64_t dropped_binary = 0;          ///< control or non-ASCII bytes before the first NUL
  std::uint64_t bad_commands = 0;            ///< answered (error illegal_command_form) etc.
  std::uint64_t steps = 0;                   ///< Match steps run
  std::uint64_t synch_timeouts = 0;          ///< synch cycles that ended by mini::synch_timeout_ms
  std::uint64_t clients_gone = 0;            ///< clients given up after mini::synch_max_misses
  std::uint64_t says = 0, says_dropped = 0;  ///< says received / lost to mini::comm_* faults
};

/// A communication breakdown window [cycles of game time, end exclusive].
struct Breakdown {
  Cycle start = 0;
  Cycle end = 0;
};

/// Opens the socket rcssserver gives every client (player, trainer, coach, monitor) after its
/// init: replies come from it and the client talks to it afterwards.
using SocketFactory = std::function<Expected<std::unique_ptr<net::Transport>>()>;

}  // namespace unison::server
