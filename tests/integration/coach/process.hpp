#pragma once
// Child processes for the app tests: fork + execve with extra environment, output to files, its
// own process group (so a test can end exactly what it started), wait with a deadline.
#include <fcntl.h>
#include <netinet/in.h>
#include <signal.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <sstream>
#include <string>
#include <thread>
#include <tuple>
#include <vector>

namespace unison::test {

struct Child {
  pid_t pid = -1;
  std::string out_file;
};

inline Child spawn(const std::vector<std::string>& argv, const std::map<std::string, std::string>& env,
                   const std::string& out_file) {
  Child c;
  c.out_file = out_file;
  c.pid = fork();
  if (c.pid == 0) {
    setpgid(0, 0);
    const int fd = open(out_file.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (fd >= 0) {
      dup2(fd, 1);
      dup2(fd, 2);
      close(fd);
    }
    for (const auto& [k, v] : env) setenv(k.c_str(), v.c_str(), 1);
    std::vector<char*> args;
    for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
    args.push_back(nullptr);
    execv(args[0], args.data());
    _exit(127);
  }
  if (c.pid > 0) setpgid(c.pid, c.pid);
  return c;
}

/// Waits for the child; nullopt when it is still running at the deadline. Otherwise the raw
/// wait status.
inline std::optional<int> wait_for(const Child& c, std::chrono::milliseconds timeout) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  while (true) {
    int status = 0;
    const pid_t r = waitpid(c.pid, &status, WNOHANG);
    if (r == c.pid) return status;
    if (r < 0) return std::nullopt;
    if (std::chrono::steady_clock::now() >= deadline) return std::nullopt;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
}

/// Ends the child's process group (only what this test started) and reaps the child.
inline void end_group(const Child& c, int sig = SIGKILL) {
  if (c.pid <= 0) return;
  kill(-c.pid, sig);
  int status = 0;
  waitpid(c.pid, &status, 0);
}

inline std::string read_text(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

inline void write_script(const std::filesystem::path& p, const std::string& text) {
  std::ofstream(p) << text;
  std::filesystem::permissions(p, std::filesystem::perms::owner_all | std::filesystem::perms::group_read |
                                      std::filesystem::perms::group_exec);
}

/// A UDP port free on every interface (rcssserver binds all of them), with port+1 and port+2.
inline int free_port_triple() {
  for (int tries = 0; tries < 50; ++tries) {
    const int s = socket(AF_INET, SOCK_DGRAM, 0);
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_addr.s_addr = htonl(INADDR_ANY);
    a.sin_port = 0;
    bind(s, reinterpret_cast<sockaddr*>(&a), sizeof a);
    socklen_t len = sizeof a;
    getsockname(s, reinterpret_cast<sockaddr*>(&a), &len);
    close(s);
    const int base = ntohs(a.sin_port);
    if (base > 65000) continue;
    bool ok = true;
    for (int k = 0; k < 3 && ok; ++k) {
      const int t = socket(AF_INET, SOCK_DGRAM, 0);
      sockaddr_in b{};
      b.sin_family = AF_INET;
      b.sin_addr.s_addr = htonl(INADDR_ANY);
      b.sin_port = htons(static_cast<std::uint16_t>(base + k));
      ok = bind(t, reinterpret_cast<sockaddr*>(&b), sizeof b) == 0;
      close(t);
    }
    if (ok) return base;
  }
  return 0;
}

/// The programs of a short match: this build's binaries and the checkout (scripts/start-team.sh).
struct MatchPrograms {
  std::string server, player, coach, source_dir;
};

/// Plays Unison vs Solo on `progs.server` in synch mode, `half_time` [s] a half, into `dir` (the
/// rcg/rcl at its top, the teams' logs under logs/, each team's output in TEAM.out); the players
/// are stopped by their recorded PIDs afterwards. False, with the reason in `why`, when the match
/// did not finish within `timeout`.
inline bool play_unison_vs_solo(const std::filesystem::path& dir, const MatchPrograms& progs, int half_time,
                                std::chrono::milliseconds timeout, std::string& why) {
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir / "pids");
  const int port = free_port_triple();
  if (port <= 0) {
    why = "no free port triple";
    return false;
  }
  for (const auto& [file, team, extra] :
       {std::tuple{"left.sh", "Unison", ""}, std::tuple{"right.sh", "Solo", " --strategy solo"}}) {
    write_script(dir / file, "#!/bin/sh\nUNISON_PLAYER='" + progs.player + "' UNISON_COACH='" + progs.coach +
                                 "' UNISON_PID_DIR='" + (dir / "pids").string() + "' exec '" +
                                 progs.source_dir + "/scripts/start-team.sh' -h 127.0.0.1 -p " +
                                 std::to_string(port) + " -t " + team + extra + " --log-dir '" +
                                 (dir / "logs").string() + "' > '" + (dir / team).string() + ".out' 2>&1\n");
  }
  const Child server = spawn(
      {progs.server, "server::synch_mode=true", "server::auto_mode=true",
       "server::half_time=" + std::to_string(half_time), "server::nr_extra_halfs=0",
       "server::penalty_shoot_outs=false", "server::port=" + std::to_string(port),
       "server::coach_port=" + std::to_string(port + 1), "server::olcoach_port=" + std::to_string(port + 2),
       "server::team_l_start=" + (dir / "left.sh").string(),
       "server::team_r_start=" + (dir / "right.sh").string(), "server::game_log_dir=" + dir.string(),
       "server::text_log_dir=" + dir.string()},
      {}, (dir / "server.out").string());
  const auto status = wait_for(server, timeout);
  if (!status) end_group(server);
  const std::string kill = "UNISON_PID_DIR='" + (dir / "pids").string() + "' '" + progs.source_dir +
                           "/scripts/kill-team.sh' >/dev/null 2>&1";
  if (std::system(kill.c_str()) != 0) {
    // kill-team.sh reports players that had already ended; the match result is what counts.
  }
  if (!status) why = "unison-server did not finish the short match; see " + dir.string();
  return status.has_value();
}

}  // namespace unison::test
