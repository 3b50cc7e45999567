// unison-server: an rcssserver-compatible soccer server (see server-mini/README.md).
//
//   unison-server server::synch_mode=true server::auto_mode=true
//       server::team_l_start='./start.sh -t A' server::team_r_start='./start.sh -t B'
//
// Signals: SIGINT/SIGTERM are blocked from the start and polled once per cycle with sigpending(),
// so no handler runs at an arbitrary point and no mutable static is needed; the loop then ends,
// the logs are finished (result line, close, rename) and the started teams are stopped. The teams
// run in their own process groups (setpgid) with the signals unblocked again.

#include <fcntl.h>
#include <signal.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <initializer_list>
#include <optional>
#include <string>
#include <thread>

#include "unison/net/udp_transport.hpp"
#include "unison/server/options.hpp"
#include "unison/server/server.hpp"

namespace {

using unison::server::Options;

/// Starts `command` through /bin/sh -c in a new process group; returns its pid (= pgid) or -1.
pid_t start_team(const std::string& command, const sigset_t& unblock) {
  const pid_t pid = fork();
  if (pid < 0) return -1;
  if (pid == 0) {
    setpgid(0, 0);
    sigprocmask(SIG_UNBLOCK, &unblock, nullptr);
    execl("/bin/sh", "sh", "-c", command.c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  setpgid(pid, pid);  // also in the parent, so the group exists before we might signal it
  return pid;
}

/// rcssserver's killTeams sends SIGINT. We then wait up to 5 s for every process of the teams'
/// groups, not only for their leaders: a start script may end at once (helios-base's start.sh) or
/// before its players, which still flush and close their logs; then SIGKILL what is left.
void stop_teams(std::initializer_list<pid_t> pgids) {
  for (const pid_t g : pgids)
    if (g > 0) kill(-g, SIGINT);
  // Reaps our children in the groups: the leaders, and the players too when this server is the
  // init of a pid namespace (orphans are reparented to it).
  const auto reap = [&] {
    for (const pid_t g : pgids) {
      int status = 0;
      while (g > 0 && waitpid(-g, &status, WNOHANG) > 0) {
      }
    }
  };
  const auto alive = [&] {
    return std::any_of(pgids.begin(), pgids.end(), [](pid_t g) { return g > 0 && kill(-g, 0) == 0; });
  };
  for (int i = 0; i < 500; ++i) {
    reap();
    if (!alive()) return;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  for (const pid_t g : pgids)
    if (g > 0) kill(-g, SIGKILL);
  reap();
}

unison::Expected<std::unique_ptr<unison::net::Transport>> open_udp(const Options& o, int port) {
  unison::net::UdpOptions u;
  u.bind_address = o.mini.bind;
  u.port = static_cast<std::uint16_t>(port);
  u.reuse_address = port != 0;
  // Receive whole datagrams (64 KiB) so that the server can count and drop the oversized ones
  // itself (mini::max_datagram) instead of reading a cut prefix as a command.
  u.max_datagram = 65536;
  auto t = unison::net::UdpTransport::open(u);
  if (!t) return unison::unexpected(t.error());
  return std::unique_ptr<unison::net::Transport>(std::make_unique<unison::net::UdpTransport>(std::move(*t)));
}

}  // namespace

int main(int argc, char** argv) {
  auto parsed = unison::server::parse_command_line(argc, argv);
  if (!parsed) {
    std::fprintf(stderr, "unison-server: %s\n", parsed.error().message.c_str());
    return 2;
  }
  const Options& o = *parsed;
  if (o.help) {
    std::fputs(unison::server::help_text().c_str(), stdout);
    return 0;
  }

  sigset_t stop_signals;
  sigemptyset(&stop_signals);
  sigaddset(&stop_signals, SIGINT);
  sigaddset(&stop_signals, SIGTERM);
  sigprocmask(SIG_BLOCK, &stop_signals, nullptr);
  signal(SIGPIPE, SIG_IGN);

  auto player_port = open_udp(o, o.server.port);
  if (!player_port) {
    std::fprintf(stderr, "unison-server: %s\n", player_port.error().message.c_str());
    return 1;
  }
  unison::SteadyClock clock;
  unison::server::Server server(
      o, std::move(*player_port), [&o] { return open_udp(o, 0); }, clock);
  if (auto coach = open_udp(o, o.server.olcoach_port))
    server.set_coach_port(std::move(*coach));
  else
    std::fprintf(stderr, "unison-server: online coach port: %s\n", coach.error().message.c_str());
  if (auto trainer = open_udp(o, o.server.coach_port))
    server.set_trainer_port(std::move(*trainer));
  else
    std::fprintf(stderr, "unison-server: trainer port: %s\n", trainer.error().message.c_str());

  if (auto r = server.open_logs(std::chrono::system_clock::now()); !r) {
    std::fprintf(stderr, "unison-server: %s\n", r.error().message.c_str());
    return 1;
  }

  pid_t team_l = -1, team_r = -1;
  if (o.server.auto_mode && !o.server.team_l_start.empty())
    team_l = start_team(o.server.team_l_start, stop_signals);
  bool right_started = false;
  bool stop_requested = false;

  // The wall time from kick-off on (the 6000 cycles of play) apart from the whole run: before it,
  // rcssserver's synch mode sleeps 50 ms per cycle (kick_off_wait 100 cycles: 5 s).
  std::optional<std::chrono::steady_clock::time_point> kick_off;
  auto should_stop = [&] {
    if (!kick_off && server.match().time() > 0) kick_off = std::chrono::steady_clock::now();
    sigset_t pending;
    sigpending(&pending);
    if (sigismember(&pending, SIGINT) || sigismember(&pending, SIGTERM)) stop_requested = true;
    // The right team is started once the left one has connected (rcssserver auto mode).
    if (o.server.auto_mode && !right_started && !o.server.team_r_start.empty() &&
        (o.server.team_l_start.empty() || server.match().player_count(unison::Side::Left) > 0)) {
      team_r = start_team(o.server.team_r_start, stop_signals);
      right_started = true;
    }
    return stop_requested;
  };

  const auto t0 = std::chrono::steady_clock::now();
  auto result = server.run(should_stop);
  const auto end = std::chrono::steady_clock::now();
  const double wall = std::chrono::duration<double>(end - t0).count();
  const double play_wall = kick_off ? std::chrono::duration<double>(end - *kick_off).count() : 0.0;
  stop_teams({team_l, team_r});
  if (!result) {
    std::fprintf(stderr, "unison-server: %s\n", result.error().message.c_str());
    return 1;
  }
  const auto& st = server.stats();
  const auto& m = server.match();
  std::fprintf(
      stderr,
      "unison-server: %s at cycle %d, %s %d - %d %s, %.1f s wall (%.1f s from kick-off); log %s; datagrams "
      "%llu, dropped "
      "oversized %llu binary %llu, bad commands %llu, synch timeouts %llu, clients gone %llu\n",
      stop_requested ? "stopped" : "match over", m.time(), m.team(unison::Side::Left).name.c_str(),
      m.team(unison::Side::Left).score, m.team(unison::Side::Right).score,
      m.team(unison::Side::Right).name.c_str(), wall, play_wall, result->c_str(),
      static_cast<unsigned long long>(st.datagrams), static_cast<unsigned long long>(st.dropped_oversized),
      static_cast<unsigned long long>(st.dropped_binary), static_cast<unsigned long long>(st.bad_commands),
      static_cast<unsigned long long>(st.synch_timeouts), static_cast<unsigned long long>(st.clients_gone));
  return 0;
}
