#pragma once
// UdpTransport: a bound UDP socket (Boost.Asio, hidden behind a pimpl).
//
// rcssserver's way of talking, which the server reproduces with one UdpTransport per client: a
// client sends `(init ...)` to the well-known port 6000; the server answers from a NEW socket
// with an ephemeral port, and the client sends everything after that to the address the answer
// came from (Datagram::from). Unlike rcssserver (which binds all interfaces and has no option
// for it) the bind address is an option; the default is loopback.

#include <chrono>
#include <cstddef>
#include <memory>
#include <optional>
#include <span>
#include <string>

#include "unison/base/expected.hpp"
#include "unison/net/transport.hpp"

namespace unison::net {

struct UdpOptions {
  std::string bind_address = "127.0.0.1";  ///< numeric address or host name; "0.0.0.0" = all
  std::uint16_t port = 0;                  ///< 0 = an ephemeral port chosen by the system
  /// [bytes] receive buffer per datagram. 65536 holds any UDP datagram, so nothing is ever cut;
  /// a smaller value (rcssserver uses 8192) cuts longer datagrams and flags them truncated.
  std::size_t max_datagram = 65536;
  bool reuse_address = false;  ///< SO_REUSEADDR (lets a restarted server rebind 6000 at once)
};

class UdpTransport final : public Transport {
 public:
  /// Opens and binds the socket. Errors: "cannot resolve bind address 'x': ...",
  /// "cannot bind 127.0.0.1:6000: Address already in use".
  static Expected<UdpTransport> open(const UdpOptions& options = {});

  UdpTransport(UdpTransport&&) noexcept;
  UdpTransport& operator=(UdpTransport&&) noexcept;
  ~UdpTransport() override;

  Expected<void> send(const Endpoint& to, std::string_view data) override;
  /// One sendmmsg(2) per 64 datagrams; a full send buffer is waited for as in send().
  std::size_t send_burst(const Endpoint& to, std::span<const std::string> datagrams) override;
  /// Reads with recvmmsg(2), up to 8 datagrams a call, and hands them out one at a time: a
  /// client woken by a burst (sense_body, see, think) drains it with one system call.
  std::optional<Datagram> try_receive() override;
  std::optional<Datagram> receive(std::chrono::milliseconds timeout) override;
  [[nodiscard]] Endpoint local_endpoint() const override;
  [[nodiscard]] TransportStats stats() const override;
  [[nodiscard]] int poll_descriptor() const override;
  /// True when the last read took more datagrams from the socket than were handed out yet.
  [[nodiscard]] bool has_queued() const override;

 private:
  struct Impl;
  explicit UdpTransport(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace unison::net
