#include "unison/net/udp_transport.hpp"

#include <poll.h>

#include <boost/asio/io_context.hpp>
#include <boost/asio/ip/address.hpp>
#include <boost/asio/ip/udp.hpp>
#include <unordered_map>
#include <vector>

namespace unison::net {

namespace asio = boost::asio;
using asio::ip::udp;

struct UdpTransport::Impl {
  asio::io_context io;
  udp::socket socket{io};
  Endpoint local;
  std::vector<char> buffer;
  TransportStats stats;
  /// Destinations already converted to Asio form: a server sends to the same few peers each cycle.
  std::unordered_map<Endpoint, udp::endpoint> resolved;

  Expected<udp::endpoint> to_asio(const Endpoint& e) {
    if (auto it = resolved.find(e); it != resolved.end()) return it->second;
    boost::system::error_code ec;
    asio::ip::address addr = asio::ip::make_address(e.address, ec);
    if (ec) {
      udp::resolver resolver(io);
      auto results = resolver.resolve(udp::v4(), e.address, std::to_string(e.port), ec);
      if (ec || results.empty())
        return unexpected("cannot resolve address '" + e.address + "': " + ec.message());
      addr = results.begin()->endpoint().address();
    }
    udp::endpoint ep(addr, e.port);
    if (resolved.size() > 4096) resolved.clear();  // bound the cache; peers are few in practice
    resolved.emplace(e, ep);
    return ep;
  }

  /// One non-blocking receive; nullopt when nothing is waiting.
  std::optional<Datagram> read_one() {
    // Errors such as ECONNREFUSED (an ICMP port-unreachable from an earlier send) are reported
    // by some stacks on the next receive; they are not datagrams, so skip and count them.
    for (int attempt = 0; attempt < 8; ++attempt) {
      udp::endpoint sender;
      boost::system::error_code ec;
      // MSG_TRUNC (Linux) makes recvfrom return the datagram's real length even when it was
      // longer than the buffer, which is how a cut datagram is detected.
      const std::size_t n = socket.receive_from(asio::buffer(buffer), sender, MSG_TRUNC, ec);
      if (ec == asio::error::would_block || ec == asio::error::try_again) return std::nullopt;
      if (ec) {
        ++stats.receive_errors;
        continue;
      }
      Datagram d;
      d.truncated = n > buffer.size();
      d.data.assign(buffer.data(), std::min(n, buffer.size()));
      d.from = Endpoint{sender.address().to_string(), sender.port()};
      ++stats.received;
      if (d.truncated) ++stats.truncated;
      return d;
    }
    return std::nullopt;
  }
};

UdpTransport::UdpTransport(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
UdpTransport::UdpTransport(UdpTransport&&) noexcept = default;
UdpTransport& UdpTransport::operator=(UdpTransport&&) noexcept = default;
UdpTransport::~UdpTransport() = default;

Expected<UdpTransport> UdpTransport::open(const UdpOptions& options) {
  auto impl = std::make_unique<Impl>();
  impl->buffer.resize(std::max<std::size_t>(options.max_datagram, 1));
  boost::system::error_code ec;
  asio::ip::address addr = asio::ip::make_address(options.bind_address, ec);
  if (ec) {
    udp::resolver resolver(impl->io);
    auto results = resolver.resolve(udp::v4(), options.bind_address, "0", ec);
    if (ec || results.empty())
      return unexpected("cannot resolve bind address '" + options.bind_address + "': " + ec.message());
    addr = results.begin()->endpoint().address();
  }
  const udp::endpoint bind_ep(addr, options.port);
  const std::string where = Endpoint{addr.to_string(), options.port}.to_string();
  impl->socket.open(bind_ep.protocol(), ec);
  if (ec) return unexpected("cannot open a UDP socket for " + where + ": " + ec.message());
  if (options.reuse_address) impl->socket.set_option(udp::socket::reuse_address(true), ec);
  impl->socket.bind(bind_ep, ec);
  if (ec) return unexpected("cannot bind " + where + ": " + ec.message());
  impl->socket.non_blocking(true, ec);
  if (ec) return unexpected("cannot make " + where + " non-blocking: " + ec.message());
  const udp::endpoint actual = impl->socket.local_endpoint(ec);
  if (ec) return unexpected("cannot read the local endpoint of " + where + ": " + ec.message());
  impl->local = Endpoint{actual.address().to_string(), actual.port()};
  return UdpTransport(std::move(impl));
}

Expected<void> UdpTransport::send(const Endpoint& to, std::string_view data) {
  auto dest = impl_->to_asio(to);
  if (!dest) {
    ++impl_->stats.send_errors;
    return unexpected(dest.error());
  }
  boost::system::error_code ec;
  impl_->socket.send_to(asio::buffer(data.data(), data.size()), *dest, 0, ec);
  if (ec == asio::error::would_block || ec == asio::error::try_again) {
    // The kernel's send buffer is full: wait until it drains (briefly), then retry once.
    pollfd p{impl_->socket.native_handle(), POLLOUT, 0};
    ::poll(&p, 1, 100);
    ec.clear();
    impl_->socket.send_to(asio::buffer(data.data(), data.size()), *dest, 0, ec);
  }
  if (ec) {
    ++impl_->stats.send_errors;
    return unexpected("cannot send " + std::to_string(data.size()) + " bytes to " + to.to_string() + ": " +
                      ec.message());
  }
  ++impl_->stats.sent;
  return {};
}

std::optional<Datagram> UdpTransport::try_receive() { return impl_->read_one(); }

std::optional<Datagram> UdpTransport::receive(std::chrono::milliseconds timeout) {
  using Clock = std::chrono::steady_clock;
  const auto deadline = Clock::now() + timeout;
  for (;;) {
    if (auto d = impl_->read_one()) return d;
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - Clock::now());
    if (left.count() <= 0) return std::nullopt;
    // Wait for readability with poll(2) on the socket's descriptor: one socket, no handlers to
    // run, so this is simpler and cheaper than an async_receive + io_context::run_for.
    pollfd p{impl_->socket.native_handle(), POLLIN, 0};
    const int r = ::poll(&p, 1, static_cast<int>(left.count()) + 1);
    if (r == 0) return impl_->read_one();
  }
}

Endpoint UdpTransport::local_endpoint() const { return impl_->local; }
TransportStats UdpTransport::stats() const { return impl_->stats; }
int UdpTransport::poll_descriptor() const { return impl_->socket.native_handle(); }

}  // namespace unison::net
