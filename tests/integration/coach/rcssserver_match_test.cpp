// A full Unison vs Solo match on the real rcssserver (env RCSSSERVER names the binary), in synch
// mode, both teams started by scripts/start-team.sh (11 players + the coach each) as the
// server's team_l_start / team_r_start. Checked from the server's own records: every show of the
// rcg (cycles 1..6000 but the half-time 3000 rcssserver never writes) has 22 enabled players, the rcl has 22
// player inits and 2 coach inits and no (bye), the server never reported a missed cycle, and the coach's
// types are in the rcg (distinct, goalie type 0). Run inside `unshare --net --pid --fork --mount-proc` when
// that works (a private loopback, so the default ports and nothing else on the machine), else on
// free ports (rcssserver binds all interfaces and has no option against it).
#include <gtest/gtest.h>

#include <chrono>
#include <cstdio>
#include <regex>
#include <set>

#include "process.hpp"

namespace unison {
namespace {

namespace fs = std::filesystem;

bool unshare_works() {
  return std::system("unshare --net --pid --fork --mount-proc true >/dev/null 2>&1") == 0 &&
         std::system("command -v ip >/dev/null 2>&1") == 0;
}

TEST(RealServerMatch, UnisonVsSoloFullSynchMatchKeeps22PlayersAndEveryCycle) {
  const char* rcss = std::getenv("RCSSSERVER");
  if (!rcss || !*rcss) GTEST_SKIP() << "env RCSSSERVER is not set: the real-server match was skipped";
  if (!fs::exists(rcss)) GTEST_SKIP() << "RCSSSERVER=" << rcss << " does not exist: skipped";
  ASSERT_TRUE(fs::exists(UNISON_PLAYER_BIN)) << UNISON_PLAYER_BIN;
  ASSERT_TRUE(fs::exists(UNISON_COACH_BIN)) << UNISON_COACH_BIN;
  const fs::path dir = fs::temp_directory_path() / ("unison_rcss_match_" + std::to_string(getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir / "pids");
  const bool ns = unshare_works();
  const int port = ns ? 6000 : test::free_port_triple();
  ASSERT_GT(port, 0);
  const std::string src = UNISON_SOURCE_DIR;
  // team_*_start values must not contain spaces: small wrappers in the temp folder.
  for (const auto& [file, team, extra] :
       {std::tuple{"left.sh", "Unison", ""}, std::tuple{"right.sh", "Solo", " --strategy solo"}}) {
    test::write_script(
        dir / file, std::string("#!/bin/sh\n") + "UNISON_PLAYER='" + UNISON_PLAYER_BIN + "' UNISON_COACH='" +
                        UNISON_COACH_BIN + "' UNISON_PID_DIR='" + (dir / "pids").string() + "' exec '" + src +
                        "/scripts/start-team.sh' -h 127.0.0.1 -p " + std::to_string(port) + " -t " + team +
                        extra + " > '" + (dir / team).string() + ".out' 2>&1\n");
  }
  const fs::path rcss_dir = fs::path(rcss).parent_path();
  std::string server =
      std::string("exec '") + rcss + "'" + " server::synch_mode=true server::auto_mode=true" +
      " server::nr_extra_halfs=0 server::penalty_shoot_outs=false" + " server::port=" + std::to_string(port) +
      " server::coach_port=" + std::to_string(port + 1) +
      " server::olcoach_port=" + std::to_string(port + 2) + " server::team_l_start='" +
      (dir / "left.sh").string() + "' server::team_r_start='" + (dir / "right.sh").string() +
      "' server::game_log_dir='" + dir.string() + "' server::text_log_dir='" + dir.string() +
      "' server::keepaway_log_dir='" + dir.string() + "'\n";
  test::write_script(dir / "run.sh", std::string("#!/bin/sh\ncd '") + dir.string() + "'\n" +
                                         (ns ? "ip link set lo up\n" : "") + server);
  std::vector<std::string> argv;
  if (ns)
    argv = {"/usr/bin/unshare", "--net", "--pid", "--fork", "--mount-proc", (dir / "run.sh").string()};
  else
    argv = {"/bin/sh", (dir / "run.sh").string()};
  if (ns && !fs::exists(argv[0])) argv[0] = "/bin/unshare";
  const char* old_ld = std::getenv("LD_LIBRARY_PATH");
  const auto t0 = std::chrono::steady_clock::now();
  const test::Child child =
      test::spawn(argv,
                  {{"HOME", dir.string()},
                   {"LD_LIBRARY_PATH", rcss_dir.string() + (old_ld ? ":" + std::string(old_ld) : "")}},
                  (dir / "server.out").string());
  ASSERT_GT(child.pid, 0);
  const auto status = test::wait_for(child, std::chrono::minutes(6));
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (!status) test::end_group(child);
  // Without the namespace the players exit on their own when the server is gone; make sure.
  std::system(
      ("UNISON_PID_DIR='" + (dir / "pids").string() + "' '" + src + "/scripts/kill-team.sh' >/dev/null 2>&1")
          .c_str());
  ASSERT_TRUE(status) << "the match did not end within 6 minutes; see " << dir;

  fs::path rcg, rcl;
  for (const auto& e : fs::directory_iterator(dir)) {
    if (e.path().extension() == ".rcg") rcg = e.path();
    if (e.path().extension() == ".rcl") rcl = e.path();
  }
  ASSERT_FALSE(rcg.empty()) << "no rcg in " << dir;
  ASSERT_FALSE(rcl.empty()) << "no rcl in " << dir;
  const std::string server_out = test::read_text(dir / "server.out");

  // rcg: every show (cycle) with its 22 players enabled; the types the coaches gave.
  std::ifstream in(rcg);
  std::string line;
  std::set<int> cycles;
  int shows = 0, full_shows = 0, max_cycle = 0;
  std::map<std::string, int> first_types;  // "l 3" -> type at the first show
  const std::regex player_re(R"(\(\((l|r) (\d+)\) (\d+) (0x[0-9a-f]+|\d+) )");
  while (std::getline(in, line)) {
    if (line.rfind("(show ", 0) != 0) continue;
    ++shows;
    const int t = std::atoi(line.c_str() + 6);
    cycles.insert(t);
    max_cycle = std::max(max_cycle, t);
    int enabled = 0;
    for (auto it = std::sregex_iterator(line.begin(), line.end(), player_re); it != std::sregex_iterator();
         ++it) {
      const long state = std::strtol((*it)[4].str().c_str(), nullptr, 0);
      if (state != 0) ++enabled;
      const std::string key = (*it)[1].str() + " " + (*it)[2].str();
      if (!first_types.count(key)) first_types[key] = std::stoi((*it)[3].str());
    }
    if (enabled == 22) ++full_shows;
  }
  // rcssserver writes no show for cycle 3000 (the half-time whistle): the helios-base match in
  // fixtures/rcssserver-19/logs has none either. Every other cycle must be there.
  int missing = 0;
  for (int c = 1; c <= 6000; ++c) missing += (cycles.count(c) || c == 3000) ? 0 : 1;
  // rcl: who connected, who left.
  const std::string rcl_text = test::read_text(rcl);
  auto count = [&](const std::string& needle) {
    int n = 0;
    for (std::size_t p = rcl_text.find(needle); p != std::string::npos; p = rcl_text.find(needle, p + 1)) ++n;
    return n;
  };
  int inits = 0;  // "Recv Unison_7: (init Unison (version 18))" (the coach is "Unison_Coach")
  const std::regex init_re(R"(Recv (Unison|Solo)_\d+: \(init )");
  for (auto it = std::sregex_iterator(rcl_text.begin(), rcl_text.end(), init_re);
       it != std::sregex_iterator(); ++it)
    ++inits;
  const int coach_inits = count("Recv Unison_Coach: (init") + count("Recv Solo_Coach: (init");
  const int byes = count("(bye)");
  const int missed_cycles = [&] {
    int n = 0;
    for (std::size_t p = server_out.find("missed a cycle"); p != std::string::npos;
         p = server_out.find("missed a cycle", p + 1))
      ++n;
    return n;
  }();
  std::smatch sm;
  const std::string name = rcg.filename().string();
  std::string score = "?";
  if (std::regex_search(name, sm, std::regex(R"(-(.+)_(\d+)-vs-(.+)_(\d+)\.rcg)")))
    score = sm[1].str() + " " + sm[2].str() + " - " + sm[4].str() + " " + sm[3].str();
  std::set<int> types_l, types_r;
  for (const auto& [k, t] : first_types) (k[0] == 'l' ? types_l : types_r).insert(t);
  std::printf(
      "real rcssserver (%s, %s): wall %.1f s; %d shows, cycles up to %d, %d of 1..6000 missing (3000 "
      "excepted), %d shows with "
      "22 enabled players; rcl: %d player inits, %d coach inits, %d (bye); server reported %d missed cycles; "
      "distinct types l %zu r %zu; score %s\n",
      rcss, ns ? "in a private network namespace" : ("on port " + std::to_string(port)).c_str(), wall, shows,
      max_cycle, missing, full_shows, inits, coach_inits, byes, missed_cycles, types_l.size(), types_r.size(),
      score.c_str());
  EXPECT_EQ(inits, 22);
  EXPECT_EQ(coach_inits, 2);
  EXPECT_EQ(byes, 0);
  EXPECT_GE(max_cycle, 6000);
  EXPECT_EQ(missing, 0);
  EXPECT_EQ(full_shows, shows);
  EXPECT_EQ(missed_cycles, 0) << server_out.substr(0, 2000);
  EXPECT_EQ(types_l.size(), 11u);  // the coach gave each player its own type (pt_max 1)
  EXPECT_EQ(types_r.size(), 11u);
  EXPECT_EQ(first_types["l 1"], 0);  // the goalies keep type 0
  EXPECT_EQ(first_types["r 1"], 0);
  if (!HasFailure()) fs::remove_all(dir);
}

}  // namespace
}  // namespace unison
