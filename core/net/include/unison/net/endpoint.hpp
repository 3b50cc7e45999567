#pragma once
// Endpoint: where a datagram comes from or goes to (IPv4/IPv6 address text + UDP port).

#include <compare>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>

#include "unison/base/expected.hpp"

namespace unison::net {

/// A UDP endpoint as plain values, so that it can key maps and be printed without Asio.
/// `address` is numeric text ("127.0.0.1", "::1"); UdpTransport reports senders in that form.
struct Endpoint {
  std::string address = "127.0.0.1";
  std::uint16_t port = 0;

  friend bool operator==(const Endpoint&, const Endpoint&) = default;
  friend std::strong_ordering operator<=>(const Endpoint&, const Endpoint&) = default;
  /// "127.0.0.1:6000" ("[::1]:6000" for IPv6).
  [[nodiscard]] std::string to_string() const;
};

/// The numeric IPv4 address of a host name or address ("localhost" -> "127.0.0.1"), as the
/// clients' -h HOST option takes it. The error names the host and the resolver's reason.
Expected<std::string> resolve_host(const std::string& host);

}  // namespace unison::net

template <>
struct std::hash<unison::net::Endpoint> {
  std::size_t operator()(const unison::net::Endpoint& e) const noexcept {
    const std::size_t h = std::hash<std::string>{}(e.address);
    return h ^ (static_cast<std::size_t>(e.port) * 0x9e3779b97f4a7c15ULL + (h << 6) + (h >> 2));
  }
};
