// build/bin/unison-coach as a program:
//  * against a fake online-coach port over UDP on 127.0.0.1, in this test, that replays what the
//    real rcssserver 19 sent helios-base's coach (fixtures/rcssserver-19/transcripts/coach.txt.gz)
//    and records every command the coach sends;
//  * in a short synch match on unison-server (if built), both teams started by
//    scripts/start-team.sh with their coach: the types the coach chose must be in the rcg.
#include <gtest/gtest.h>

#include <atomic>
#include <nlohmann/json.hpp>
#include <regex>
#include <set>
#include <thread>

#include "process.hpp"
#include "unison/logio/text_file.hpp"
#include "unison/net/udp_transport.hpp"

namespace unison {
namespace {

namespace fs = std::filesystem;

// env UNISON_SERVER overrides the unison-server binary of this build.
std::string unison_server_bin() {
  const char* e = std::getenv("UNISON_SERVER");
  return e && *e ? std::string(e) : std::string(UNISON_SERVER_BIN);
}

std::vector<std::string> transcript_server_datagrams() {
  std::vector<std::string> out;
  auto r =
      logio::LineReader::open(std::string(UNISON_FIXTURES_DIR) + "/rcssserver-19/transcripts/coach.txt.gz");
  if (!r) return out;
  while (auto l = r->next()) {
    if (l->rfind("S> ", 0) != 0) continue;
    const auto close = l->find("] ");
    if (close == std::string_view::npos) continue;
    const std::string_view d = l->substr(close + 2);
    if (d.rfind("(change_player_type", 0) == 0 || d.rfind("(ok change_player_type", 0) == 0) continue;
    out.emplace_back(d);
  }
  return out;
}

std::string c_string(const std::string& d) { return d.substr(0, d.find('\0')); }

TEST(CoachApp, AgainstAFakeCoachPortOverUdp) {
  const auto dgrams = transcript_server_datagrams();
  ASSERT_GT(dgrams.size(), 1000u);
  auto init_port = net::UdpTransport::open({});
  auto own_port = net::UdpTransport::open({});
  ASSERT_TRUE(init_port && own_port);
  const fs::path dir = fs::temp_directory_path() / ("unison_coach_app_" + std::to_string(getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  const test::Child coach = test::spawn(
      {UNISON_COACH_BIN, "-h", "127.0.0.1", "-p", std::to_string(init_port->local_endpoint().port), "-t",
       "HELIOS_A", "--log-dir", dir.string(), "--server-timeout", "1500", "--formations",
       std::string(UNISON_SOURCE_DIR) + "/formations"},
      {}, (dir / "coach.out").string());
  ASSERT_GT(coach.pid, 0);

  int thinks = 0, dones = 0, eye_on = 0, unterminated = 0, other = 0;
  std::vector<std::pair<int, int>> changes;
  bool after_kick_off = false;
  std::set<int> taken;
  auto hello = init_port->receive(std::chrono::milliseconds(5000));
  ASSERT_TRUE(hello);
  EXPECT_EQ(c_string(hello->data), "(init HELIOS_A (version 18))");
  const net::Endpoint client = hello->from;
  bool kicked_off = false;
  auto handle = [&](const std::string& raw) {
    if (raw.empty() || raw.back() != '\0') ++unterminated;
    const std::string cmd = c_string(raw);
    int u = 0, t = 0;
    if (cmd == "(done)") {
      ++dones;
    } else if (cmd == "(eye on)") {
      ++eye_on;
      (void)own_port->send(client, std::string("(ok eye on)") + '\0');
    } else if (std::sscanf(cmd.c_str(), "(change_player_type %d %d)", &u, &t) == 2) {
      if (kicked_off) after_kick_off = true;
      changes.emplace_back(u, t);
      const std::string reply = taken.insert(t).second ? "(ok change_player_type " + std::to_string(u) + " " +
                                                             std::to_string(t) + ")"
                                                       : std::string("(warning max_of_that_type_on_field)");
      (void)own_port->send(client, reply + '\0');
    } else {
      ++other;
    }
  };
  for (const std::string& d : dgrams) {
    if (d.find("referee kick_off") != std::string::npos) kicked_off = true;
    (void)own_port->send(client, d + '\0');
    if (d == "(think)") {
      ++thinks;
      while (auto r = own_port->receive(std::chrono::milliseconds(3000))) {
        handle(r->data);
        if (c_string(r->data) == "(done)") break;
      }
    } else {
      while (auto r = own_port->try_receive()) handle(r->data);
    }
  }
  // Now the server "goes away": the coach must notice and exit by itself.
  const auto status = test::wait_for(coach, std::chrono::seconds(10));
  if (!status) test::end_group(coach);
  const std::string out = test::read_text(dir / "coach.out");
  std::printf(
      "fake server over UDP: %zu datagrams replayed, %d thinks, %d (done), %d (eye on), %zu type changes, %d "
      "other, %d not NUL-terminated; coach said: %s\n",
      dgrams.size(), thinks, dones, eye_on, changes.size(), other, unterminated,
      out.substr(out.rfind("unison-coach ") == std::string::npos ? 0 : out.rfind("unison-coach ")).c_str());
  ASSERT_TRUE(status) << "the coach did not exit after the server went away";
  EXPECT_TRUE(WIFEXITED(*status));
  EXPECT_EQ(WEXITSTATUS(*status), 0);
  EXPECT_NE(out.find("the server went away"), std::string::npos);
  EXPECT_EQ(dones, thinks);
  EXPECT_GE(eye_on, 1);
  EXPECT_EQ(other, 0);
  EXPECT_EQ(unterminated, 0);
  EXPECT_FALSE(after_kick_off);
  ASSERT_EQ(changes.size(), 11u);
  EXPECT_EQ(changes.front(), (std::pair<int, int>{1, 0}));
  EXPECT_EQ(taken.size(), 11u);
  const auto j = nlohmann::json::parse(test::read_text(dir / "HELIOS_A-coach.json"));
  EXPECT_EQ(j["changes"].size(), 11u);
  if (!HasFailure()) fs::remove_all(dir);
}

TEST(CoachApp, HelpAndBadOptions) {
  const fs::path dir = fs::temp_directory_path() / ("unison_coach_help_" + std::to_string(getpid()));
  fs::create_directories(dir);
  const test::Child help = test::spawn({UNISON_COACH_BIN, "--help"}, {}, (dir / "help.out").string());
  const auto s1 = test::wait_for(help, std::chrono::seconds(10));
  ASSERT_TRUE(s1);
  EXPECT_EQ(WEXITSTATUS(*s1), 0);
  const std::string text = test::read_text(dir / "help.out");
  for (const char* opt :
       {"--host", "--port", "--team", "--version", "--log-dir", "--formations", "--no-hetero"})
    EXPECT_NE(text.find(opt), std::string::npos) << opt;
  const test::Child bad =
      test::spawn({UNISON_COACH_BIN, "--port", "notaport"}, {}, (dir / "bad.out").string());
  const auto s2 = test::wait_for(bad, std::chrono::seconds(10));
  ASSERT_TRUE(s2);
  EXPECT_EQ(WEXITSTATUS(*s2), 2);
  // Nobody on the port: a clear message and exit code 1 (5 tries of 1 s).
  const int port = test::free_port_triple();
  const test::Child none =
      test::spawn({UNISON_COACH_BIN, "-p", std::to_string(port)}, {}, (dir / "none.out").string());
  const auto s3 = test::wait_for(none, std::chrono::seconds(20));
  ASSERT_TRUE(s3);
  EXPECT_EQ(WEXITSTATUS(*s3), 1);
  const std::string none_text = test::read_text(dir / "none.out");
  std::printf("no server: %s", none_text.c_str());
  EXPECT_NE(none_text.find("no reply from the server"), std::string::npos);
  fs::remove_all(dir);
}

TEST(CoachApp, ShortSynchMatchOnUnisonServer) {
  if (!fs::exists(unison_server_bin())) GTEST_SKIP() << unison_server_bin() << " is not built: skipped";
  const fs::path dir = fs::temp_directory_path() / ("unison_coach_userver_" + std::to_string(getpid()));
  std::string why;
  ASSERT_TRUE(test::play_unison_vs_solo(
      dir, {unison_server_bin(), UNISON_PLAYER_BIN, UNISON_COACH_BIN, UNISON_SOURCE_DIR}, 10,
      std::chrono::minutes(3), why))
      << why;
  fs::path rcg;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.path().extension() == ".rcg") rcg = e.path();
  ASSERT_FALSE(rcg.empty()) << "no rcg in " << dir;
  std::ifstream in(rcg);
  std::string line;
  std::map<std::string, int> types;
  const std::regex player_re(R"(\(\((l|r) (\d+)\) (\d+) )");
  while (std::getline(in, line)) {
    if (line.rfind("(show ", 0) != 0) continue;
    for (auto it = std::sregex_iterator(line.begin(), line.end(), player_re); it != std::sregex_iterator();
         ++it)
      types[(*it)[1].str() + " " + (*it)[2].str()] = std::stoi((*it)[3].str());
    break;  // the first show: after the kick-off assignment
  }
  std::set<int> l, r;
  for (const auto& [k, t] : types) (k[0] == 'l' ? l : r).insert(t);
  const auto coach_json = dir / "logs" / "Unison-coach.json";
  const bool coach_wrote = fs::exists(coach_json);
  std::printf(
      "unison-server short match: %zu players in the first show, distinct types l %zu r %zu, coach record "
      "%s\n",
      types.size(), l.size(), r.size(), coach_wrote ? "written" : "missing");
  ASSERT_TRUE(coach_wrote) << "the coach made no assignment";
  if (l.size() == 1 && *l.begin() == 0) {
    const std::string team_out = test::read_text(dir / "Unison.out");
    FAIL() << "unison-server did not apply the coach's change_player_type (all types 0); coach output: "
           << team_out.substr(
                  team_out.find("unison-coach") == std::string::npos ? 0 : team_out.find("unison-coach"),
                  600);
  }
  const auto j = nlohmann::json::parse(test::read_text(coach_json));
  int matched = 0;
  for (const auto& role : j["roles"]) {
    EXPECT_EQ(types["l " + std::to_string(role["unum"].get<int>())], role["type"].get<int>()) << role.dump();
    ++matched;
  }
  std::printf("the rcg has the coach's type for %d of 11 roles\n", matched);
  EXPECT_EQ(l.size(), 11u);
  EXPECT_EQ(types["l 1"], 0);
  if (!HasFailure()) fs::remove_all(dir);
}

}  // namespace
}  // namespace unison
