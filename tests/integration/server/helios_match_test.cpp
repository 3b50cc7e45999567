// A real team on unison-server: helios-base vs helios-base for a full match (synch mode, auto
// mode, no extra time), when HELIOS_BASE_DIR names a helios-base build (the folder holding
// start.sh and sample_player); skipped otherwise. Checks: the server ends the match by itself,
// the rcg has 6000 cycles with both halves, all 22 players are on the field in every show after
// the kick-off, and no client was given up (the server's summary line: "clients gone 0").
// Prints the score and the wall time.
#include <fmt/core.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>
#include <vector>

#include "unison/logio/rcg.hpp"

namespace {

namespace fs = std::filesystem;

struct ShowCheck : unison::logio::RcgVisitor {
  int shows = 0, full_shows = 0, kick_off_r_3000 = 0;
  unison::Cycle last = 0;
  std::string result;
  void on_show(const unison::protocol::ShowRecord& r, std::size_t) override {
    ++shows;
    last = r.time;
    int on = 0;
    for (const auto& p : r.players) on += p.state != 0 ? 1 : 0;
    if (on == 22) ++full_shows;
  }
  void on_playmode(const unison::protocol::PlaymodeRecord& r, std::size_t) override {
    // rcssserver logs the second half's kick-off with the first show after it: (playmode 3001 kick_off_r).
    if ((r.time == 3000 || r.time == 3001) && r.mode == unison::PlayMode::KickOffRight) ++kick_off_r_3000;
  }
  void on_msg(const unison::protocol::MsgRecord& r, std::size_t) override {
    if (r.text.starts_with("(result")) result = r.text;
  }
};

TEST(HeliosMatch, FullMatchWith22PlayersConnectedThroughout) {
  // HELIOS_BASE_DIR: the helios-base checkout (its programs stay in src/) or that src/ itself.
  const char* env = std::getenv("HELIOS_BASE_DIR");
  fs::path helios;
  for (const fs::path& d : {fs::path(env ? env : ""), fs::path(env ? env : "") / "src"})
    if (env && *env && helios.empty() && fs::exists(d / "start.sh") && fs::exists(d / "sample_player"))
      helios = fs::absolute(d);
  if (helios.empty()) {
    std::printf(
        "helios match: skipped (HELIOS_BASE_DIR does not name a helios-base build with start.sh and "
        "sample_player in it or in its src/)\n");
    GTEST_SKIP() << "env HELIOS_BASE_DIR does not name a helios-base build (start.sh and sample_player in it "
                    "or in its src/)";
  }
  const fs::path dir = fs::temp_directory_path() / fmt::format("unison_helios_{}", ::getpid());
  fs::remove_all(dir);
  fs::create_directories(dir);
  // Ports of our own, so that a server on 6000 elsewhere does not interfere.
  const int port = 20000 + static_cast<int>(::getpid() % 20000) / 4 * 4;
  auto team = [&](const char* name) {
    return fmt::format("{} -t {} -p {} -P {}", (helios / "start.sh").string(), name, port, port + 2);
  };
  const std::vector<std::string> args = {
      "unison-server",
      "server::synch_mode=true",
      "server::auto_mode=true",
      fmt::format("server::port={}", port),
      fmt::format("server::coach_port={}", port + 1),
      fmt::format("server::olcoach_port={}", port + 2),
      "server::nr_extra_halfs=0",
      "server::penalty_shoot_outs=false",
      "server::game_logging=true",
      "server::text_logging=false",
      "server::game_log_fixed=true",
      "server::game_log_fixed_name=helios",
      fmt::format("server::game_log_dir={}", dir.string()),
      fmt::format("server::team_l_start={}", team("HELIOS_A")),
      fmt::format("server::team_r_start={}", team("HELIOS_B")),
  };
  const fs::path err = dir / "server.stderr.txt";
  const auto t0 = std::chrono::steady_clock::now();
  const pid_t pid = fork();
  if (pid == 0) {
    std::vector<char*> argv;
    for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    if (FILE* f = std::freopen(err.c_str(), "w", stderr)) (void)f;
    if (FILE* f = std::freopen((dir / "server.stdout.txt").c_str(), "w", stdout)) (void)f;
    execv(UNISON_SERVER_BIN, argv.data());
    _exit(127);
  }
  int status = 0, code = -1;
  for (int i = 0; i < 15 * 60 * 10; ++i) {  // at most 15 minutes
    if (waitpid(pid, &status, WNOHANG) == pid) {
      code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
      break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  if (code < 0) {
    kill(pid, SIGINT);
    waitpid(pid, &status, 0);
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::ifstream in(err);
  const std::string summary((std::istreambuf_iterator<char>(in)), {});
  ASSERT_EQ(code, 0) << summary;
  EXPECT_NE(summary.find("match over"), std::string::npos) << summary;
  EXPECT_NE(summary.find("clients gone 0"), std::string::npos) << summary;
  ShowCheck check;
  auto read = unison::logio::read_rcg((dir / "helios.rcg").string(), check);
  ASSERT_TRUE(read) << read.error().message;
  EXPECT_EQ(check.last, 6000);
  EXPECT_EQ(check.kick_off_r_3000, 1) << "the second half starts with kick_off_r at 3000";
  EXPECT_EQ(check.full_shows, check.shows) << "22 players on the field in every show";
  const auto& last_team = read->last_team;
  ASSERT_TRUE(last_team);
  std::printf("helios match: %s %d - %d %s, %d shows (%d with 22 players), %.1f s wall; %s\n",
              last_team->teams.left.c_str(), last_team->teams.score_l, last_team->teams.score_r,
              last_team->teams.right.c_str(), check.shows, check.full_shows, wall, check.result.c_str());
  fs::remove_all(dir);
}

}  // namespace
