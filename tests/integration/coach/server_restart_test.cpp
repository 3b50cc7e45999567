// Robustness: a connected unison-player and unison-coach survive a server restart by exiting
// cleanly (exit code 0, no signal) with a clear message. The server (unison-server if built,
// else the real rcssserver named by env RCSSSERVER) is killed with SIGKILL and a new one is
// started at once on the same ports: it does not know the old clients, whose per-client ports
// are gone, so they hear nothing more and must notice.
#include <gtest/gtest.h>

#include "process.hpp"

namespace unison {
namespace {

namespace fs = std::filesystem;

// env UNISON_SERVER overrides the unison-server binary of this build.
std::string unison_server_bin() {
  const char* e = std::getenv("UNISON_SERVER");
  return e && *e ? std::string(e) : std::string(UNISON_SERVER_BIN);
}

struct ServerCmd {
  std::vector<std::string> argv;
  std::map<std::string, std::string> env;
  std::string name;
};

std::optional<ServerCmd> server_command(int port, const fs::path& dir) {
  const std::vector<std::string> ports = {
      "server::port=" + std::to_string(port), "server::coach_port=" + std::to_string(port + 1),
      "server::olcoach_port=" + std::to_string(port + 2), "server::game_log_dir=" + dir.string(),
      "server::text_log_dir=" + dir.string()};
  if (fs::exists(unison_server_bin())) {
    ServerCmd c{{unison_server_bin()}, {}, "unison-server"};
    c.argv.insert(c.argv.end(), ports.begin(), ports.end());
    return c;
  }
  const char* rcss = std::getenv("RCSSSERVER");
  if (rcss && *rcss && fs::exists(rcss)) {
    ServerCmd c{{rcss},
                {{"HOME", dir.string()}, {"LD_LIBRARY_PATH", fs::path(rcss).parent_path().string()}},
                "rcssserver"};
    c.argv.insert(c.argv.end(), ports.begin(), ports.end());
    c.argv.push_back("server::keepaway_log_dir=" + dir.string());
    return c;
  }
  return std::nullopt;
}

TEST(ServerRestart, PlayerAndCoachExitCleanlyWithAClearMessage) {
  const fs::path dir = fs::temp_directory_path() / ("unison_restart_" + std::to_string(getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  const int port = test::free_port_triple();
  ASSERT_GT(port, 0);
  const auto cmd = server_command(port, dir);
  if (!cmd)
    GTEST_SKIP() << "neither unison-server (" << unison_server_bin() << ") nor env RCSSSERVER: skipped";
  const test::Child first = test::spawn(cmd->argv, cmd->env, (dir / "server1.out").string());
  std::this_thread::sleep_for(std::chrono::milliseconds(700));
  const std::string formations = std::string(UNISON_SOURCE_DIR) + "/formations";
  const test::Child player =
      test::spawn({UNISON_PLAYER_BIN, "-h", "127.0.0.1", "-p", std::to_string(port), "-t", "Restart", "-g",
                   "--server-timeout", "2000", "--formations", formations},
                  {}, (dir / "player.out").string());
  std::this_thread::sleep_for(std::chrono::milliseconds(500));
  const test::Child coach =
      test::spawn({UNISON_COACH_BIN, "-h", "127.0.0.1", "-p", std::to_string(port + 2), "-t", "Restart",
                   "--server-timeout", "2000", "--formations", formations},
                  {}, (dir / "coach.out").string());
  // Connected and running for a while (longer than their silence timeout).
  std::this_thread::sleep_for(std::chrono::milliseconds(3000));
  const bool player_alive = !test::wait_for(player, std::chrono::milliseconds(0));
  const bool coach_alive = !test::wait_for(coach, std::chrono::milliseconds(0));
  // The restart.
  test::end_group(first, SIGKILL);
  const test::Child second = test::spawn(cmd->argv, cmd->env, (dir / "server2.out").string());
  const auto t0 = std::chrono::steady_clock::now();
  const auto ps = test::wait_for(player, std::chrono::seconds(15));
  const double player_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const auto cs = test::wait_for(coach, std::chrono::seconds(15));
  const double coach_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const bool second_alive = !test::wait_for(second, std::chrono::milliseconds(0));
  if (!ps) test::end_group(player);
  if (!cs) test::end_group(coach);
  test::end_group(second, SIGKILL);
  const std::string pout = test::read_text(dir / "player.out"), cout = test::read_text(dir / "coach.out");
  auto last_line = [](const std::string& s, const char* head) {
    const auto p = s.rfind(head);
    return p == std::string::npos ? std::string("(none)") : s.substr(p, s.find('\n', p) - p);
  };
  std::printf(
      "%s restarted: player alive before %d, exited after %.1f s: %s\n  coach alive before %d, exited after "
      "%.1f s: %s\n",
      cmd->name.c_str(), player_alive, player_s, last_line(pout, "unison-player").c_str(), coach_alive,
      coach_s, last_line(cout, "unison-coach").c_str());
  EXPECT_TRUE(player_alive) << pout;
  EXPECT_TRUE(coach_alive) << cout;
  EXPECT_TRUE(second_alive);
  ASSERT_TRUE(ps) << "the player did not exit after the restart";
  ASSERT_TRUE(cs) << "the coach did not exit after the restart";
  EXPECT_TRUE(WIFEXITED(*ps)) << "player ended by signal " << (WIFSIGNALED(*ps) ? WTERMSIG(*ps) : 0);
  EXPECT_TRUE(WIFEXITED(*cs)) << "coach ended by signal " << (WIFSIGNALED(*cs) ? WTERMSIG(*cs) : 0);
  if (WIFEXITED(*ps)) {
    EXPECT_EQ(WEXITSTATUS(*ps), 0);
  }
  if (WIFEXITED(*cs)) {
    EXPECT_EQ(WEXITSTATUS(*cs), 0);
  }
  EXPECT_NE(pout.find("the server went away"), std::string::npos) << pout;
  EXPECT_NE(cout.find("the server went away"), std::string::npos) << cout;
  // Before the restart the coach saw only the goalie; after its wait it kept it at type 0.
  EXPECT_NE(cout.find("player 1 (Goalie) -> type 0"), std::string::npos) << cout;
  if (!HasFailure()) fs::remove_all(dir);
}

}  // namespace
}  // namespace unison
