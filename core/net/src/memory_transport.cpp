#include "unison/net/memory_transport.hpp"

#include <condition_variable>
#include <deque>
#include <map>
#include <mutex>

namespace unison::net {

struct MemoryNetwork::State {
  struct Port {
    std::deque<Datagram> queue;
    TransportStats stats;
  };
  explicit State(std::size_t max) : max_datagram(max) {}
  const std::size_t max_datagram;
  mutable std::mutex mutex;
  std::condition_variable arrived;
  std::map<Endpoint, Port> ports;  ///< bound endpoints (ordered: deterministic iteration)
  std::uint16_t next_ephemeral = 32768;
  std::uint64_t dropped = 0;
};

MemoryNetwork::MemoryNetwork(std::size_t max_datagram) : state_(std::make_shared<State>(max_datagram)) {}
MemoryNetwork::~MemoryNetwork() = default;

Expected<std::unique_ptr<MemoryTransport>> MemoryNetwork::open(std::string address, std::uint16_t port) {
  std::lock_guard lock(state_->mutex);
  Endpoint local{std::move(address), port};
  if (port == 0) {
    // Ephemeral ports in order (like a fresh kernel would mostly do), skipping bound ones.
    for (int tries = 0; tries < 65536 - 32768; ++tries) {
      local.port = state_->next_ephemeral;
      state_->next_ephemeral = state_->next_ephemeral == 65535 ? 32768 : state_->next_ephemeral + 1;
      if (!state_->ports.contains(local)) break;
      local.port = 0;
    }
    if (local.port == 0) return unexpected("no free ephemeral port on " + local.address);
  }
  if (state_->ports.contains(local)) return unexpected(local.to_string() + " is already bound");
  state_->ports.emplace(local, State::Port{});
  return std::unique_ptr<MemoryTransport>(new MemoryTransport(state_, std::move(local)));
}

std::uint64_t MemoryNetwork::dropped() const {
  std::lock_guard lock(state_->mutex);
  return state_->dropped;
}

std::size_t MemoryNetwork::pending() const {
  std::lock_guard lock(state_->mutex);
  std::size_t n = 0;
  for (const auto& [ep, port] : state_->ports) n += port.queue.size();
  return n;
}

MemoryTransport::MemoryTransport(std::shared_ptr<MemoryNetwork::State> state, Endpoint local)
    : state_(std::move(state)), local_(std::move(local)) {}

MemoryTransport::~MemoryTransport() {
  std::lock_guard lock(state_->mutex);
  state_->ports.erase(local_);
}

Expected<void> MemoryTransport::send(const Endpoint& to, std::string_view data) {
  std::unique_lock lock(state_->mutex);
  auto& me = state_->ports.at(local_);
  auto it = state_->ports.find(to);
  if (it == state_->ports.end()) {
    // UDP semantics: the send itself succeeds, the datagram is lost.
    ++state_->dropped;
    ++me.stats.send_errors;
    return {};
  }
  ++me.stats.sent;
  Datagram d;
  d.truncated = data.size() > state_->max_datagram;
  d.data.assign(data.substr(0, state_->max_datagram));
  d.from = local_;
  it->second.queue.push_back(std::move(d));
  lock.unlock();
  state_->arrived.notify_all();
  return {};
}

std::optional<Datagram> MemoryTransport::try_receive() { return receive(std::chrono::milliseconds(0)); }

std::optional<Datagram> MemoryTransport::receive(std::chrono::milliseconds timeout) {
  std::unique_lock lock(state_->mutex);
  auto& me = state_->ports.at(local_);
  if (me.queue.empty() && timeout.count() > 0)
    state_->arrived.wait_for(lock, timeout, [&] { return !me.queue.empty(); });
  if (me.queue.empty()) return std::nullopt;
  Datagram d = std::move(me.queue.front());
  me.queue.pop_front();
  ++me.stats.received;
  if (d.truncated) ++me.stats.truncated;
  return d;
}

TransportStats MemoryTransport::stats() const {
  std::lock_guard lock(state_->mutex);
  return state_->ports.at(local_).stats;
}

std::size_t MemoryTransport::pending() const {
  std::lock_guard lock(state_->mutex);
  return state_->ports.at(local_).queue.size();
}

}  // namespace unison::net
