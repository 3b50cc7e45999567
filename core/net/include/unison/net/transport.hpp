#pragma once
// Transport: send and receive whole datagrams. The server, the agents and the monitor client talk
// through this interface, so that tests can swap UDP for the in-memory switchboard.

#include <chrono>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "unison/base/expected.hpp"
#include "unison/net/endpoint.hpp"

namespace unison::net {

/// One received datagram. `data` holds the raw bytes (binary-safe, may contain NULs: callers that
/// want rcssserver's C-string view cut at the first NUL themselves).
struct Datagram {
  std::string data;
  Endpoint from;
  /// True when the datagram was longer than the receiver's buffer and was cut to its size.
  bool truncated = false;
};

/// Counters a transport keeps instead of throwing from the per-cycle loop.
struct TransportStats {
  std::uint64_t sent = 0;            ///< datagrams handed to the network
  std::uint64_t received = 0;        ///< datagrams returned by receive/try_receive
  std::uint64_t send_errors = 0;     ///< sends that failed (or, in memory, went to nobody)
  std::uint64_t receive_errors = 0;  ///< receive errors skipped (e.g. ICMP port unreachable)
  std::uint64_t truncated = 0;       ///< received datagrams cut to the buffer size
};

class Transport {
 public:
  virtual ~Transport() = default;

  /// Sends one datagram. An error names the destination and the system's reason; UDP gives no
  /// delivery guarantee, so success only means "handed to the network".
  virtual Expected<void> send(const Endpoint& to, std::string_view data) = 0;
  /// Sends `datagrams` to one destination, in order and back to back: the same datagrams as one
  /// send() each, but UDP hands a whole burst to the kernel with one sendmmsg(2), so that the
  /// receiver finds it queued when it wakes (one wake-up per burst instead of, when the woken
  /// receiver preempts the sender after a sendto, one per datagram) and the sender makes one
  /// system call. Returns how many were handed to the network; failures are counted in stats().
  virtual std::size_t send_burst(const Endpoint& to, std::span<const std::string> datagrams);
  /// The next datagram if one is waiting, without blocking.
  virtual std::optional<Datagram> try_receive() = 0;
  /// The next datagram, waiting at most `timeout`; nullopt on timeout. timeout 0 = try_receive.
  virtual std::optional<Datagram> receive(std::chrono::milliseconds timeout) = 0;
  /// The address and port this transport is bound to (the real port when opened with port 0).
  [[nodiscard]] virtual Endpoint local_endpoint() const = 0;
  [[nodiscard]] virtual TransportStats stats() const = 0;
  /// A descriptor poll(2) reports readable when a datagram waits (UDP), or -1 (in memory).
  [[nodiscard]] virtual int poll_descriptor() const { return -1; }
  /// True when a datagram is known to be waiting without asking the system (in memory).
  [[nodiscard]] virtual bool has_queued() const { return false; }
};

/// Waits until one of `transports` has a datagram waiting, at most `timeout`; true when one has
/// (a datagram may still be refused by try_receive, e.g. an ICMP error). One ppoll(2) over every
/// UDP descriptor, so a loop over many sockets sleeps instead of spinning; in-memory transports
/// are checked first and, when no UDP socket is among them, the wait is at most 100 us (their
/// datagrams arrive from the caller's own thread or from a test's threads).
bool wait_any(std::span<Transport* const> transports, std::chrono::microseconds timeout);

/// Waits on many transports with one epoll(7) set that persists between waits (rebuilt only when
/// the list of descriptors changes), and tells which of them are readable, so that a loop woken
/// ~22 times a cycle (the server's (done)s) reads only the sockets that have something: with
/// wait_any every descriptor was registered anew at each wake and every socket read after it.
/// The transports of a list must stay alive between waits (a closed descriptor leaves the set).
class ReadySet {
 public:
  ReadySet() = default;
  ReadySet(const ReadySet&) = delete;
  ReadySet& operator=(const ReadySet&) = delete;
  ~ReadySet();

  /// Waits until one of `transports` has a datagram, at most `timeout` (rounded up to whole ms),
  /// and returns one flag per transport: 1 = read it (it may have datagrams), 0 = it has none.
  /// A transport without a descriptor (in memory) is always 1, and with no descriptor at all the
  /// wait is at most 100 us, as in wait_any. All 1 when the set cannot be made (descriptor limit:
  /// then it waits with wait_any) or after an interrupted wait (EINTR), which returns at once.
  std::span<const std::uint8_t> wait(std::span<Transport* const> transports,
                                     std::chrono::microseconds timeout);
  /// The flags of the last wait came from the epoll set (false: all 1 for one of the reasons above).
  [[nodiscard]] bool selective() const { return selective_; }

 private:
  int epoll_fd_ = -1;
  std::vector<std::pair<int, std::size_t>> registered_, wanted_;  ///< (descriptor, list index)
  std::vector<std::uint8_t> ready_;
  bool selective_ = false;
};

}  // namespace unison::net
