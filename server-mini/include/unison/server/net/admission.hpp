#pragma once
// Datagram admission: the one check every server socket (players, init port, trainer, online
// coach, monitor) applies before reading a datagram as text.

#include <cstddef>
#include <optional>
#include <string_view>

#include "unison/net/transport.hpp"
#include "unison/server/server_io.hpp"

namespace unison::server {

/// A datagram accepted as protocol text.
struct AdmittedDatagram {
  std::string_view text;        ///< up to the first NUL (rcssserver reads C strings)
  bool nul_terminated = false;  ///< a NUL was present (v8+ clients are warned when not)
};

/// Bytes rcssserver's text protocol never carries: control characters other than tab/newline/
/// carriage return, and anything >= 0x7f.
bool is_binary(std::string_view s);

/// Longer than `max_bytes` (mini::max_datagram; rcssserver 19 crashes on those) -> dropped and
/// counted in stats.dropped_oversized; binary before the first NUL -> dropped and counted in
/// stats.dropped_binary; otherwise the text up to the first NUL. The text views `d.data`.
std::optional<AdmittedDatagram> admit_datagram(const net::Datagram& d, std::size_t max_bytes,
                                               ServerStats& stats);

/// Sends `text` NUL-terminated, as rcssserver sends every message; a failed UDP send is counted
/// by the transport, never fatal.
void send_message(net::Transport& socket, const net::Endpoint& to, std::string_view text);

}  // namespace unison::server
