#include "cycle_scheduler.hpp"

#include <algorithm>
#include <chrono>

#include "coach/online_coach_port.hpp"
#include "coach/trainer_port.hpp"
#include "command_executor.hpp"
#include "handshake.hpp"
#include "hearing.hpp"
#include "monitor/monitor_port.hpp"
#include "player_sessions.hpp"
#include "unison/protocol/server_messages.hpp"
#include "unison/server/match_control.hpp"

namespace unison::server {

namespace {
/// [us] The longest sleep of one wait: a clock that does not advance (tests) or a signal never
/// blocks the loop for long.
constexpr std::chrono::microseconds kMaxWait{20000};

/// Asynchronous see: the interval of a view width as a multiple of server::send_step (rcssserver
/// Player::setViewMode: narrow 0.5, normal 1, wide 2; halved again for low quality).
double view_width_factor(ViewWidth w) {
  switch (w) {
    case ViewWidth::Narrow: return 0.5;
    case ViewWidth::Normal: return 1.0;
    default: return 2.0;
  }
}
constexpr double kLowQualityFactor = 0.5;
}  // namespace

CycleScheduler::CycleScheduler(const Options& options, const Clock& clock, Match& match, ScheduledParts parts,
                               Rng& sensor_rng, ServerStats& stats)
    : options_(options),
      clock_(clock),
      match_(match),
      parts_(parts),
      sensor_rng_(sensor_rng),
      stats_(stats) {}

int CycleScheduler::poll() {
  int handled = 0;
  // Right after a wait_for_datagrams that polled every socket, only the sockets it found
  // readable (and any it could not poll) are read, once: a synch cycle wakes ~22 times for the
  // (done)s, and reading all ~25 sockets until a round finds nothing cost ~50 failing recvfrom
  // calls per wake-up. Anything that arrived since is found by the next wait at once. Without
  // that hint (a poll() of its own), every socket is read until a round finds nothing.
  const bool hinted = ready_hint_;
  ready_hint_ = false;
  auto is_ready = [&](const net::Transport* t) {
    if (!hinted) return true;
    const auto it = std::find(wait_list_.begin(), wait_list_.end(), t);
    return it == wait_list_.end() || ready_[static_cast<std::size_t>(it - wait_list_.begin())] != 0;
  };
  for (;;) {
    bool any = false;
    // Reads every datagram waiting on one socket and hands each to its handler.
    auto drain = [&](net::Transport* socket, auto&& handle) {
      if (!socket || !is_ready(socket)) return;
      while (auto d = socket->try_receive()) {
        ++handled;
        ++stats_.datagrams;
        any = true;
        handle(*d);
        // After a wait, one datagram per readable socket: a (done) comes alone, and the
        // level-triggered wait reports a socket with more at once (no failing read per socket).
        if (hinted) break;
      }
    };
    drain(&parts_.handshake.init_port(), [&](const net::Datagram& d) { parts_.handshake.handle(d); });
    // Index loops: handling may add sessions, monitors and coaches (never removes them).
    for (std::size_t i = 0; i < parts_.sessions.size(); ++i) {
      PlayerSession& c = parts_.sessions[i];
      drain(c.socket.get(), [&](const net::Datagram& d) { parts_.executor.handle(c, d); });
    }
    drain(parts_.coaches.port(), [&](const net::Datagram& d) { parts_.coaches.handle_port(d); });
    for (std::size_t i = 0; i < parts_.monitors.size(); ++i) {
      Monitor& mon = parts_.monitors[i];
      drain(mon.socket.get(), [&](const net::Datagram& d) { parts_.monitors.handle(mon, d); });
    }
    for (std::size_t i = 0; i < parts_.coaches.size(); ++i) {
      OnlineCoach& co = parts_.coaches[i];
      drain(co.socket.get(), [&](const net::Datagram& d) { parts_.coaches.handle(co, d); });
    }
    drain(parts_.trainer.port(), [&](const net::Datagram& d) { parts_.trainer.handle_port(d); });
    drain(parts_.trainer.socket(), [&](const net::Datagram& d) { parts_.trainer.handle(d); });
    if (!any || hinted) break;
  }
  return handled;
}

void CycleScheduler::wait_for_datagrams(Clock::TimePoint until) {
  // The server wakes as soon as a client speaks and spends no system time while it waits.
  wait_list_.clear();
  wait_list_.push_back(&parts_.handshake.init_port());
  for (const auto& c : parts_.sessions.all()) wait_list_.push_back(c->socket.get());
  wait_list_.push_back(parts_.coaches.port());
  for (std::size_t i = 0; i < parts_.monitors.size(); ++i)
    wait_list_.push_back(parts_.monitors[i].socket.get());
  for (std::size_t i = 0; i < parts_.coaches.size(); ++i)
    wait_list_.push_back(parts_.coaches[i].socket.get());
  wait_list_.push_back(parts_.trainer.port());
  if (parts_.trainer.connected()) wait_list_.push_back(parts_.trainer.socket());
  const auto left = std::chrono::duration_cast<std::chrono::microseconds>(until - clock_.now());
  auto timeout = std::clamp(left, std::chrono::microseconds{0}, kMaxWait);
  // One epoll set over the sockets, kept from wake to wake (net::ReadySet): a wake-up costs
  // O(readable sockets), and the readable ones are kept for the next poll().
  const auto ready = ready_set_.wait(wait_list_, timeout);
  ready_.assign(ready.begin(), ready.end());
  ready_hint_ = ready_set_.selective();
}

bool CycleScheduler::see_due(PlayerSession& c) const {
  if (c.sensor.synch_see) {
    // Player::sendSynchVisual -> VisualSenderPlayer::sendVisual: a per-player counter of the
    // cycles since its last see (from its connection on, not reset by change_view) reaching the
    // view width's interval, so the phase is the player's own (golden/sensors).
    if (++c.see_count >= see_interval_steps(c.sensor.width)) {
      c.see_count = 0;
      return true;
    }
    return false;
  }
  if (options_.server.synch_mode)
    return step_count_ % static_cast<std::uint64_t>(see_interval_steps(c.sensor.width)) == 0;
  // Asynchronous see every send_step ms scaled by the view (75 / 150 / 300 ms by default); one
  // see at most per cycle here (rcssserver may send two inside one 100 ms cycle).
  double interval = options_.server.send_step * view_width_factor(c.sensor.width);
  if (c.sensor.quality == ViewQuality::Low) interval *= kLowQualityFactor;
  c.see_acc_ms += options_.server.simulator_step;
  if (c.see_acc_ms >= interval) {
    c.see_acc_ms -= interval;
    return true;
  }
  return false;
}

void CycleScheduler::send_sensors(bool think) {
  Match& m = match_;
  std::string buf;
  // The pointing arms (Arm::isPointing: for point_to_duration cycles after a pointto), seen by
  // the others in (see) and (fullstate).
  arms_.clear();
  for (const auto& cp : parts_.sessions.all())
    if (cp->sensor.point_target && cp->sensor.arm_expires > 0)
      arms_.push_back(PointingArm{cp->id, *cp->sensor.point_target});
  for (std::size_t i = 0; i < parts_.sessions.size(); ++i) {
    PlayerSession& c = parts_.sessions[i];
    c.waited = false;
    if (!c.connected) continue;
    const PlayerState* p = m.player(c.id);
    if (!p) continue;
    c.waited = think;
    // A player's messages of the cycle are composed first and then sent back to back: the
    // client then wakes once for the burst instead of once per datagram (in a 22-client synch
    // match each datagram cost a context switch); what each client receives, and in which
    // order, is unchanged.
    c.hold = true;
    parts_.hearing.hear_referee(c);
    c.send(protocol::to_string(protocol::ServerMessage{make_sense_body(m, *p, c.sensor)}));
    const bool fullstate =
        c.id.side == Side::Left ? options_.server.fullstate_l : options_.server.fullstate_r;
    if (fullstate)
      c.send(protocol::to_string(protocol::ServerMessage{make_fullstate(m, *p, c.sensor, arms_)}));
    parts_.hearing.hear_says(c, buf);
    if (see_due(c))
      c.send(protocol::to_string(protocol::ServerMessage{make_see(m, *p, c.sensor, sensor_rng_, arms_)}));
    if (think) c.send("(think)");
    c.flush();
  }
  parts_.coaches.deliver_messages(buf);
  parts_.trainer.send_global_view(think);
  parts_.coaches.send_global_views(think);
  parts_.hearing.end_sensors();
}

bool CycleScheduler::all_done() const {
  // Only the players sent (think) this cycle are waited for (Stadium::doSendThink takes its list
  // of players to wait for before sending): one that connects during the wait gets its first
  // (think) next cycle and would otherwise stall this one for synch_timeout_ms.
  const auto& all = parts_.sessions.all();
  if (!std::all_of(all.begin(), all.end(),
                   [](const auto& c) { return !c->connected || !c->waited || c->done; }))
    return false;
  // The trainer and the online coaches are waited for while their eye is on (they get (think)).
  if (parts_.trainer.awaited()) return false;
  return parts_.coaches.all_done();
}

void CycleScheduler::run_synch_cycle() {
  const auto start = clock_.now();
  send_sensors(true);
  finish_synch_cycle(start);
}

void CycleScheduler::finish_synch_cycle(Clock::TimePoint start) {
  const auto deadline = start + std::chrono::milliseconds(options_.mini.synch_timeout_ms);
  bool timed_out = false;
  // Wait first, then read what the wait found readable: right after the sensors went out few
  // (done)s are in, and a poll() without the wait's hint tries every socket (~27 failing reads).
  // Nobody to wait for: one read, so that connections and commands are still taken in.
  bool polled = false;
  for (;;) {
    if (all_done()) {
      if (polled) break;
      poll();
      polled = true;
      continue;
    }
    if (clock_.now() >= deadline) {
      timed_out = true;
      break;
    }
    wait_for_datagrams(deadline);
    poll();
    polled = true;
  }
  if (timed_out) ++stats_.synch_timeouts;
  for (const auto& c : parts_.sessions.all()) {
    if (!c->connected) continue;
    if (c->done) {
      c->misses = 0;
    } else if (c->waited && ++c->misses >= options_.mini.synch_max_misses) {
      // Given up: the player stays on the field but no longer stalls the cycle.
      c->connected = false;
      ++stats_.clients_gone;
    }
    c->done = false;
  }
  // A trainer or coach that stays silent is given up the same way (no longer waited for).
  if (parts_.trainer.end_synch_cycle(options_.mini.synch_max_misses)) ++stats_.clients_gone;
  stats_.clients_gone +=
      static_cast<std::uint64_t>(parts_.coaches.end_synch_cycle(options_.mini.synch_max_misses));
  parts_.executor.execute_queued();
  // Stadium::doSendThink sleeps before_kick_off_step_ms per cycle only while time() <= 0
  // (players still connecting), not in the before_kick_off of the second half.
  if (match_.mode() == PlayMode::BeforeKickOff && match_.time() <= 0) {
    const auto min_end = start + std::chrono::milliseconds(options_.mini.before_kick_off_step_ms);
    while (clock_.now() < min_end) {
      poll();
      wait_for_datagrams(min_end);
    }
  }
  parts_.control.step();
}

void CycleScheduler::run_realtime_cycle() {
  const auto start = clock_.now();
  send_sensors(false);
  const auto end = start + std::chrono::milliseconds(options_.server.simulator_step);
  while (clock_.now() < end) {
    poll();
    wait_for_datagrams(end);
  }
  parts_.control.step();
}

void CycleScheduler::run(const std::function<bool()>& should_stop) {
  while (!match_.finished() && !should_stop()) {
    if (options_.server.synch_mode)
      run_synch_cycle();
    else
      run_realtime_cycle();
  }
  // Let clients see time_over before the logs close (sense_body + referee hear).
  send_sensors(options_.server.synch_mode);
}

}  // namespace unison::server
