#include "unison/net/udp_transport.hpp"

#include <poll.h>
#include <sys/socket.h>

#include <array>
#include <cerrno>
#include <cstring>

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
  std::unique_ptr<char[]> buffer;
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

  // Receiving: recvmmsg(2) fills up to kBatch slots of `buffer` (max_datagram bytes each) in
  // one call; the datagrams wait in `queue` (from `head` on) until try_receive hands them out.
  static constexpr unsigned kBatch = 8;
  std::size_t slot = 0;  ///< [bytes] one slot of buffer (max_datagram)
  std::vector<Datagram> queue;
  std::size_t head = 0;
  /// The last sender's address and its Endpoint: a client's datagrams all come from one peer,
  /// so the numeric text is made once instead of per datagram.
  sockaddr_storage last_from{};
  socklen_t last_from_len = 0;
  Endpoint last_endpoint;

  [[nodiscard]] bool queued() const { return head < queue.size(); }

  Datagram pop() {
    Datagram d = std::move(queue[head++]);
    if (head == queue.size()) {
      queue.clear();
      head = 0;
    }
    ++stats.received;
    if (d.truncated) ++stats.truncated;
    return d;
  }

  const Endpoint& endpoint_of(const sockaddr_storage& a, socklen_t len) {
    if (len != last_from_len || std::memcmp(&a, &last_from, len) != 0) {
      udp::endpoint ep;
      const std::size_t n = std::min<std::size_t>(len, ep.capacity());  // sockaddr_in or _in6
      std::memcpy(ep.data(), &a, n);
      ep.resize(n);
      last_endpoint = Endpoint{ep.address().to_string(), ep.port()};
      std::memcpy(&last_from, &a, len);
      last_from_len = len;
    }
    return last_endpoint;
  }

  /// Takes what the socket has (at most kBatch datagrams) into the queue; false when nothing.
  bool fill() {
    std::array<mmsghdr, kBatch> msgs{};
    std::array<iovec, kBatch> iov{};
    std::array<sockaddr_storage, kBatch> from{};
    for (unsigned i = 0; i < kBatch; ++i) {
      iov[i].iov_base = buffer.get() + i * slot;
      iov[i].iov_len = slot;
      msgs[i].msg_hdr.msg_iov = &iov[i];
      msgs[i].msg_hdr.msg_iovlen = 1;
      msgs[i].msg_hdr.msg_name = &from[i];
      msgs[i].msg_hdr.msg_namelen = sizeof(sockaddr_storage);
    }
    // Errors such as ECONNREFUSED (an ICMP port-unreachable from an earlier send) are reported
    // by some stacks on the next receive; they are not datagrams, so skip and count them.
    for (int attempt = 0; attempt < 8; ++attempt) {
      const int n = ::recvmmsg(socket.native_handle(), msgs.data(), kBatch, MSG_DONTWAIT, nullptr);
      if (n < 0) {
        if (errno == EAGAIN || errno == EWOULDBLOCK) return false;
        if (errno != EINTR) ++stats.receive_errors;
        continue;
      }
      if (n == 0) return false;
      for (int i = 0; i < n; ++i) {
        const msghdr& h = msgs[static_cast<std::size_t>(i)].msg_hdr;
        Datagram d;
        // MSG_TRUNC in msg_flags: the datagram was longer than the slot and was cut to it.
        d.truncated = (h.msg_flags & MSG_TRUNC) != 0;
        const std::size_t len = std::min<std::size_t>(msgs[static_cast<std::size_t>(i)].msg_len, slot);
        d.data.assign(buffer.get() + static_cast<std::size_t>(i) * slot, len);
        d.from = endpoint_of(from[static_cast<std::size_t>(i)], h.msg_namelen);
        queue.push_back(std::move(d));
      }
      return true;
    }
    return false;
  }

  /// One non-blocking receive; nullopt when nothing is waiting.
  std::optional<Datagram> read_one() {
    if (!queued() && !fill()) return std::nullopt;
    return pop();
  }

  /// Waits until the socket is readable, at most `ms` (poll(2)); false on timeout.
  bool wait_readable(int ms) {
    pollfd p{socket.native_handle(), POLLIN, 0};
    return ::poll(&p, 1, ms) > 0;
  }
};

UdpTransport::UdpTransport(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
UdpTransport::UdpTransport(UdpTransport&&) noexcept = default;
UdpTransport& UdpTransport::operator=(UdpTransport&&) noexcept = default;
UdpTransport::~UdpTransport() = default;

Expected<UdpTransport> UdpTransport::open(const UdpOptions& options) {
  auto impl = std::make_unique<Impl>();
  impl->slot = std::max<std::size_t>(options.max_datagram, 1);
  // Not zero-filled: the kernel writes what it receives, and only those pages are ever touched.
  impl->buffer = std::unique_ptr<char[]>(new char[impl->slot * Impl::kBatch]);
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

std::size_t UdpTransport::send_burst(const Endpoint& to, std::span<const std::string> datagrams) {
  if (datagrams.empty()) return 0;
  auto dest = impl_->to_asio(to);
  if (!dest) {
    impl_->stats.send_errors += datagrams.size();
    return 0;
  }
  constexpr std::size_t kMax = 64;
  std::array<mmsghdr, kMax> msgs{};
  std::array<iovec, kMax> iov{};
  std::size_t sent = 0;
  const int fd = impl_->socket.native_handle();
  for (std::size_t first = 0; first < datagrams.size();) {
    const std::size_t n = std::min(kMax, datagrams.size() - first);
    for (std::size_t i = 0; i < n; ++i) {
      const std::string& d = datagrams[first + i];
      iov[i].iov_base = const_cast<char*>(d.data());  // sendmsg only reads it
      iov[i].iov_len = d.size();
      msgs[i] = mmsghdr{};
      msgs[i].msg_hdr.msg_name = dest->data();
      msgs[i].msg_hdr.msg_namelen = static_cast<socklen_t>(dest->size());
      msgs[i].msg_hdr.msg_iov = &iov[i];
      msgs[i].msg_hdr.msg_iovlen = 1;
    }
    int r = ::sendmmsg(fd, msgs.data(), static_cast<unsigned>(n), 0);
    if (r < 0 && (errno == EAGAIN || errno == EWOULDBLOCK)) {
      // The kernel's send buffer is full: wait until it drains (briefly), then retry once.
      pollfd p{fd, POLLOUT, 0};
      ::poll(&p, 1, 100);
      r = ::sendmmsg(fd, msgs.data(), static_cast<unsigned>(n), 0);
    }
    if (r <= 0) {
      // The first datagram of the chunk failed (as send() would report it): count it, go on.
      ++impl_->stats.send_errors;
      ++first;
      continue;
    }
    sent += static_cast<std::size_t>(r);
    impl_->stats.sent += static_cast<std::uint64_t>(r);
    first += static_cast<std::size_t>(r);
  }
  return sent;
}

std::optional<Datagram> UdpTransport::try_receive() { return impl_->read_one(); }

std::optional<Datagram> UdpTransport::receive(std::chrono::milliseconds timeout) {
  using Clock = std::chrono::steady_clock;
  if (impl_->queued()) return impl_->pop();
  if (timeout.count() <= 0) return impl_->read_one();
  const auto deadline = Clock::now() + timeout;
  for (;;) {
    // Wait first, then read: a client calls this when it has handled everything it had, so
    // the socket is most often empty and a read first would fail (one system call per wake).
    // poll(2) on the one descriptor: no handlers to run, simpler and cheaper than an
    // async_receive + io_context::run_for.
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - Clock::now());
    const bool readable = impl_->wait_readable(static_cast<int>(std::max<long long>(left.count(), 0)) + 1);
    if (auto d = impl_->read_one()) return d;
    if (!readable || Clock::now() >= deadline) return std::nullopt;
  }
}

Endpoint UdpTransport::local_endpoint() const { return impl_->local; }
TransportStats UdpTransport::stats() const { return impl_->stats; }
int UdpTransport::poll_descriptor() const { return impl_->socket.native_handle(); }
bool UdpTransport::has_queued() const { return impl_->queued(); }

}  // namespace unison::net
