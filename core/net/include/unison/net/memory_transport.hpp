#pragma once
// MemoryNetwork + MemoryTransport: a process-local UDP switchboard for tests.
//
// Deterministic: a datagram is delivered at once, in send order, into the receiver's FIFO queue;
// ephemeral ports are handed out in order from 32768, so two runs of the same test see the same
// endpoints. A datagram to an endpoint nobody is bound to is dropped (like UDP) and counted as a
// send error. Thread-safe, so a server thread and client threads can share one network.

#include <chrono>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>

#include "unison/base/expected.hpp"
#include "unison/net/transport.hpp"

namespace unison::net {

class MemoryTransport;

class MemoryNetwork {
 public:
  /// [bytes] longest datagram delivered whole; longer ones arrive cut and flagged truncated.
  explicit MemoryNetwork(std::size_t max_datagram = 65536);
  ~MemoryNetwork();
  MemoryNetwork(const MemoryNetwork&) = delete;
  MemoryNetwork& operator=(const MemoryNetwork&) = delete;

  /// Binds a transport at address:port (port 0 = the next free ephemeral port). Error when the
  /// endpoint is taken: "127.0.0.1:6000 is already bound". Transports share the switchboard
  /// state, so either may be destroyed first.
  Expected<std::unique_ptr<MemoryTransport>> open(std::string address = "127.0.0.1", std::uint16_t port = 0);
  /// Datagrams dropped because nobody was bound at the destination.
  [[nodiscard]] std::uint64_t dropped() const;
  /// Datagrams waiting in all queues.
  [[nodiscard]] std::size_t pending() const;

 private:
  friend class MemoryTransport;
  struct State;
  std::shared_ptr<State> state_;
};

class MemoryTransport final : public Transport {
 public:
  ~MemoryTransport() override;  ///< unbinds: later datagrams to this endpoint are dropped
  MemoryTransport(const MemoryTransport&) = delete;
  MemoryTransport& operator=(const MemoryTransport&) = delete;

  Expected<void> send(const Endpoint& to, std::string_view data) override;
  std::optional<Datagram> try_receive() override;
  std::optional<Datagram> receive(std::chrono::milliseconds timeout) override;
  [[nodiscard]] Endpoint local_endpoint() const override { return local_; }
  [[nodiscard]] TransportStats stats() const override;
  /// Datagrams waiting for this transport.
  [[nodiscard]] std::size_t pending() const;
  [[nodiscard]] bool has_queued() const override { return pending() > 0; }

 private:
  friend class MemoryNetwork;
  MemoryTransport(std::shared_ptr<MemoryNetwork::State> state, Endpoint local);
  std::shared_ptr<MemoryNetwork::State> state_;
  Endpoint local_;
};

}  // namespace unison::net
