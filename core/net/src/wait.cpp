#include <poll.h>
#include <sys/epoll.h>
#include <unistd.h>

#include <algorithm>
#include <array>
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
    return std::any_of(transports.begin(), transports.end(),
                       [](Transport* t) { return t && t->has_queued(); });
  }
  const auto us = timeout.count();
  const timespec ts{static_cast<std::time_t>(us / 1000000), static_cast<long>((us % 1000000) * 1000)};
  const int r = ::ppoll(fds.data(), fds.size(), &ts, nullptr);
  if (r < 0 && errno == EINTR) return false;  // a signal: the caller checks it and waits again
  return r > 0;
}

ReadySet::~ReadySet() {
  if (epoll_fd_ >= 0) ::close(epoll_fd_);
}

std::span<const std::uint8_t> ReadySet::wait(std::span<Transport* const> transports,
                                             std::chrono::microseconds timeout) {
  timeout = std::max(timeout, std::chrono::microseconds{0});
  selective_ = false;
  ready_.assign(transports.size(), 0);
  wanted_.clear();
  for (std::size_t i = 0; i < transports.size(); ++i) {
    const Transport* t = transports[i];
    if (!t) continue;
    if (t->has_queued()) {
      ready_[i] = 1;
      timeout = std::chrono::microseconds{0};
    }
    const int fd = t->poll_descriptor();
    if (fd < 0) {
      ready_[i] = 1;  // in memory: nothing to wait on, read it every time
      continue;
    }
    wanted_.emplace_back(fd, i);
  }
  const auto all_ready = [&] {
    std::fill(ready_.begin(), ready_.end(), 1);
    return std::span<const std::uint8_t>(ready_);
  };
  if (wanted_.empty()) {
    std::this_thread::sleep_for(std::min(timeout, std::chrono::microseconds{100}));
    return ready_;
  }
  if (wanted_ != registered_ || epoll_fd_ < 0) {
    if (epoll_fd_ >= 0) ::close(epoll_fd_);
    epoll_fd_ = ::epoll_create1(EPOLL_CLOEXEC);
    registered_.clear();
    for (const auto& [fd, i] : wanted_) {
      epoll_event ev{};
      ev.events = EPOLLIN;
      ev.data.u64 = i;
      if (epoll_fd_ >= 0 && ::epoll_ctl(epoll_fd_, EPOLL_CTL_ADD, fd, &ev) != 0) {
        ::close(epoll_fd_);
        epoll_fd_ = -1;
      }
    }
    if (epoll_fd_ < 0) {
      wait_any(transports, timeout);
      return all_ready();
    }
    registered_ = wanted_;
  }
  std::array<epoll_event, 64> events{};
  const int ms = static_cast<int>((timeout.count() + 999) / 1000);
  const int r = ::epoll_wait(epoll_fd_, events.data(), static_cast<int>(events.size()), ms);
  if (r < 0) return all_ready();  // EINTR: the caller checks its stop condition
  for (int k = 0; k < r; ++k)
    ready_[static_cast<std::size_t>(events[static_cast<std::size_t>(k)].data.u64)] = 1;
  // A full event list may have left readable sockets out: then read them all.
  if (r == static_cast<int>(events.size())) return all_ready();
  selective_ = true;
  return ready_;
}

}  // namespace unison::net
