#include <poll.h>

#include <algorithm>
#include <cerrno>
#include <ctime>
#include <thread>
#include <vector>

#include "unison/net/transport.hpp"

namespace unison::net {

bool wait_any(std::span<Transport* const> transports, std::chrono::microseconds timeout) {
  std::vector<pollfd> fds;
  fds.reserve(transports.size());
  for (Transport* t : transports) {
    if (!t) continue;
    if (t->has_queued()) return true;
    if (const int fd = t->poll_descriptor(); fd >= 0) fds.push_back(pollfd{fd, POLLIN, 0});
  }
  timeout = std::max(timeout, std::chrono::microseconds{0});
  if (fds.empty()) {
    std::this_thread::sleep_for(std::min(timeout, std::chrono::microseconds{100}));
    return std::any_of(transports.begin(), transports.end(), [](Transport* t) { return t && t->has_queued(); });
  }
  const auto us = timeout.count();
  const timespec ts{static_cast<std::time_t>(us / 1000000), static_cast<long>((us % 1000000) * 1000)};
  const int r = ::ppoll(fds.data(), fds.size(), &ts, nullptr);
  if (r < 0 && errno == EINTR) return false;  // a signal: the caller checks it and waits again
  return r > 0;
}

}  // namespace unison::net
