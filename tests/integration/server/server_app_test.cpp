// build/bin/unison-server as a process: --help, SIGINT during a match (logs complete, renamed
// rcssserver-style, never cut), auto_mode starting team_l_start/team_r_start in their own
// process groups and stopping them on exit.
#include <fmt/core.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>

#include "unison/logio/rcg.hpp"
#include "unison/logio/rcl.hpp"

namespace {

namespace fs = std::filesystem;

pid_t spawn(const std::vector<std::string>& args, const fs::path& out) {
  const pid_t pid = fork();
  if (pid == 0) {
    std::vector<char*> argv;
    for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    if (FILE* f = std::freopen(out.c_str(), "w", stderr)) (void)f;
    execv(UNISON_SERVER_BIN, argv.data());
    _exit(127);
  }
  return pid;
}

int wait_exit(pid_t pid, int timeout_s) {
  for (int i = 0; i < timeout_s * 100; ++i) {
    int status = 0;
    if (waitpid(pid, &status, WNOHANG) == pid)
      return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  kill(pid, SIGKILL);
  return -1;
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

struct Counter : unison::logio::RcgVisitor {};
struct RclCounter : unison::logio::RclVisitor {
  void on_record(const unison::logio::RclRecord&, std::size_t) override {}
};

TEST(ServerApp, HelpListsTheOptions) {
  const fs::path dir = fs::temp_directory_path() / fmt::format("unison_app_help_{}", ::getpid());
  fs::create_directories(dir);
  const pid_t pid = fork();
  if (pid == 0) {
    if (FILE* f = std::freopen((dir / "help.txt").c_str(), "w", stdout)) (void)f;
    execl(UNISON_SERVER_BIN, UNISON_SERVER_BIN, "--help", static_cast<char*>(nullptr));
    _exit(127);
  }
  EXPECT_EQ(wait_exit(pid, 10), 0);
  const std::string help = slurp(dir / "help.txt");
  for (const char* opt : {"server::synch_mode", "server::team_l_start", "player::random_seed", "mini::seed",
                          "mini::comm_breakdown_every", "mini::synch_timeout_ms"})
    EXPECT_NE(help.find(opt), std::string::npos) << opt;
  fs::remove_all(dir);
}

TEST(ServerApp, SigintEndsWithCompleteRenamedLogsAndStopsTheTeams) {
  const fs::path dir = fs::temp_directory_path() / fmt::format("unison_app_sigint_{}", ::getpid());
  fs::remove_all(dir);
  fs::create_directories(dir);
  // The "teams" write their pids and sleep; the server must stop their process groups.
  const std::string team_l = fmt::format("echo $$ > {}/l.pid; exec sleep 300", dir.string());
  const std::string team_r = fmt::format("echo $$ > {}/r.pid; exec sleep 300", dir.string());
  const int port = 17000 + ::getpid() % 2000;
  const pid_t pid =
      spawn({UNISON_SERVER_BIN, fmt::format("server::port={}", port),
             fmt::format("server::coach_port={}", port + 1), fmt::format("server::olcoach_port={}", port + 2),
             "server::auto_mode=true", "server::team_l_start=" + team_l, "server::team_r_start=" + team_r,
             "server::game_log_dir=" + dir.string(), "server::text_log_dir=" + dir.string(),
             "server::game_log_dated=false", "server::text_log_dated=false"},
            dir / "stderr.txt");
  // team_r starts only after a left player connected: with no players only team_l runs.
  std::this_thread::sleep_for(std::chrono::milliseconds(800));
  ASSERT_TRUE(fs::exists(dir / "l.pid"));
  EXPECT_FALSE(fs::exists(dir / "r.pid"));
  const pid_t team_pid = std::stoi(slurp(dir / "l.pid"));
  EXPECT_EQ(kill(team_pid, 0), 0) << "team_l_start is running";
  kill(pid, SIGINT);
  EXPECT_EQ(wait_exit(pid, 10), 0) << slurp(dir / "stderr.txt");
  // The team's process group got SIGINT (then SIGKILL): it is gone (or a zombie of init).
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  const bool gone = kill(team_pid, 0) != 0 ||
                    slurp(fmt::format("/proc/{}/stat", team_pid)).find(" Z ") != std::string::npos;
  EXPECT_TRUE(gone) << "team process " << team_pid << " survived the server";
  // Logs: renamed from incomplete.* to rcssserver's name (no right team: "null"), complete.
  EXPECT_FALSE(fs::exists(dir / "incomplete.rcg"));
  const fs::path rcg = dir / "null_0.rcg";
  const fs::path rcl = dir / "null_0.rcl";
  ASSERT_TRUE(fs::exists(rcg)) << slurp(dir / "stderr.txt");
  ASSERT_TRUE(fs::exists(rcl));
  Counter c;
  auto s = unison::logio::read_rcg(rcg.string(), c);
  ASSERT_TRUE(s) << s.error().message;
  EXPECT_EQ(s->version, 6);
  EXPECT_EQ(s->server_params, 1u);
  EXPECT_EQ(s->player_types, 18u);
  EXPECT_EQ(s->msgs, 1u);  // the (result ...) line
  const std::string text = slurp(rcg);
  EXPECT_EQ(text.back(), '\n') << "last line cut";
  RclCounter rc;
  auto rs = unison::logio::read_rcl(rcl.string(), rc);
  ASSERT_TRUE(rs) << rs.error().message;
  EXPECT_FALSE(rs->last_line_cut);
  std::printf(
      "[ app ] SIGINT: exit 0, team_l process group stopped, %s complete (%zu lines, %zu player types)\n",
      rcg.filename().c_str(), s->lines, s->player_types);
  fs::remove_all(dir);
}

TEST(ServerApp, WaitsForEveryProcessOfATeamNotOnlyItsStartScript) {
  // helios-base's start.sh ends at once and leaves its players running; a player closes its logs
  // on SIGINT, which takes a moment. The server must wait for them (not SIGKILL the group as soon
  // as the start script is gone): the "player" here needs 0.3 s after SIGINT to write `closed`.
  const fs::path dir = fs::temp_directory_path() / fmt::format("unison_app_wait_{}", ::getpid());
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string player = fmt::format(
      "trap \"sleep 0.3; echo closed > {0}/closed; exit 0\" INT; echo $$ > {0}/player.pid; "
      "while :; do sleep 0.05; done",
      dir.string());
  // (A background job of a script starts with SIGINT ignored: the player resets it, as ours do.)
  const std::string team_l = "env --default-signal=INT sh -c '" + player + "' & exit 0";
  const int port = 19000 + ::getpid() % 2000;
  const pid_t pid =
      spawn({UNISON_SERVER_BIN, fmt::format("server::port={}", port),
             fmt::format("server::coach_port={}", port + 1), fmt::format("server::olcoach_port={}", port + 2),
             "server::auto_mode=true", "server::team_l_start=" + team_l,
             "server::game_log_dir=" + dir.string(), "server::text_log_dir=" + dir.string()},
            dir / "stderr.txt");
  for (int i = 0; i < 200 && !fs::exists(dir / "player.pid"); ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  ASSERT_TRUE(fs::exists(dir / "player.pid")) << slurp(dir / "stderr.txt");
  std::this_thread::sleep_for(std::chrono::milliseconds(200));  // its start script has ended by now
  kill(pid, SIGINT);
  EXPECT_EQ(wait_exit(pid, 10), 0) << slurp(dir / "stderr.txt");
  EXPECT_TRUE(fs::exists(dir / "closed")) << "the player was killed before it had closed its logs";
  std::printf("[ app ] the server waited for the player its ended start script left\n");
  fs::remove_all(dir);
}

}  // namespace
