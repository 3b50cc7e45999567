// PlayerClient against a scripted server over the in-memory network: the server side replays the
// real rcssserver datagrams of fixtures/transcripts/player.txt.gz (with garbage mixed in) and
// checks that the client answers every (think) with exactly one datagram ending in (done).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <thread>

#include "unison/app/player_client.hpp"
#include "unison/app/world_model_replay.hpp"
#include "unison/logio/text_file.hpp"
#include "unison/net/memory_transport.hpp"

namespace unison {
namespace {

std::vector<std::string> server_datagrams(const std::string& path) {
  std::vector<std::string> out;
  auto r = logio::LineReader::open(path);
  if (!r) return out;
  while (auto l = r->next()) {
    if (l->rfind("S> ", 0) != 0) continue;
    const auto close = l->find("] ");
    if (close != std::string_view::npos) out.emplace_back(l->substr(close + 2));
  }
  return out;
}

/// Equal JSON, numbers within the decision log's resolution (3 decimals: one unit of the last).
bool near_equal(const nlohmann::json& a, const nlohmann::json& b) {
  if (a.is_number() && b.is_number()) return std::fabs(a.get<double>() - b.get<double>()) <= 0.0011;
  if (a.type() != b.type() || a.size() != b.size()) return false;
  if (a.is_object()) {
    for (auto it = a.begin(); it != a.end(); ++it)
      if (!b.contains(it.key()) || !near_equal(it.value(), b[it.key()])) return false;
    return true;
  }
  if (a.is_array()) {
    for (std::size_t i = 0; i < a.size(); ++i)
      if (!near_equal(a[i], b[i])) return false;
    return true;
  }
  return a == b;
}

TEST(PlayerClient, SynchModeReplayOfARealTranscriptWithGarbage) {
  const auto dgrams =
      server_datagrams(std::string(UNISON_FIXTURES_DIR) + "/rcssserver-19/transcripts/player.txt.gz");
  ASSERT_GT(dgrams.size(), 1000u);
  auto formations = load_formation_set(std::string(UNISON_SOURCE_DIR) + "/formations");
  ASSERT_TRUE(formations) << formations.error().to_string();

  net::MemoryNetwork network;
  auto init_port = network.open("127.0.0.1", 6000);
  auto player_port = network.open("127.0.0.1", 0);
  auto client_t = network.open("127.0.0.1", 0);
  ASSERT_TRUE(init_port && player_port && client_t);

  int thinks = 0, answers = 0, done_last = 0, nul_terminated = 0, multi = 0, garbage_sent = 0;
  std::string first_answer;
  std::thread server([&] {
    auto hello = (*init_port)->receive(std::chrono::milliseconds(3000));
    if (!hello) return;
    const net::Endpoint client = hello->from;
    for (std::size_t i = 0; i < dgrams.size(); ++i) {
      const std::string& d = dgrams[i];
      (void)(*player_port)->send(client, d + std::string(1, '\0'));
      if (i % 97 == 50) {  // garbage and truncated datagrams between the real ones
        (void)(*player_port)->send(client, d.substr(0, d.size() / 2));
        (void)(*player_port)->send(client, std::string("\x01\xff(see 12 ((b) 1 2") + "garbage");
        garbage_sent += 2;
      }
      if (d == "(think)") {
        ++thinks;
        auto reply = (*player_port)->receive(std::chrono::milliseconds(2000));
        if (!reply) break;  // the client is gone: stop replaying (the assertions below report it)
        ++answers;
        if (first_answer.empty()) first_answer = reply->data;
        // A C string, as librcsc sends it (rcssserver warns about every datagram without the NUL).
        std::string_view r = reply->data;
        if (!r.empty() && r.back() == '\0') {
          ++nul_terminated;
          r.remove_suffix(1);
        }
        if (r.size() >= 6 && r.compare(r.size() - 6, 6, "(done)") == 0) ++done_last;
        // Nothing else may come for this cycle.
        if ((*player_port)->receive(std::chrono::milliseconds(0))) ++multi;
      }
    }
  });

  const std::string log_dir = (std::filesystem::temp_directory_path() / "unison_agent_app_test").string();
  std::filesystem::remove_all(log_dir);
  PlayerOptions o;
  o.team = "HELIOS_A";
  o.log_dir = log_dir;
  o.transcript = true;  // every datagram, for the world-model replay below
  // Long enough for a slow (sanitizer) build to never see the replaying server as silent.
  o.server_timeout_ms = 1500;
  NullLogger log;
  PlayerClient client(**client_t, net::Endpoint{"127.0.0.1", 6000}, o, *formations, log);
  ASSERT_TRUE(client.connect());
  const RunSummary s = client.run();
  server.join();

  std::printf(
      "replayed %zu server datagrams + %d garbage: %d thinks, %d answered (%d ending in (done), %d extra "
      "datagrams), client: %d decisions, %d datagrams received, %d dropped, synch %d; exit: %s\n",
      dgrams.size(), garbage_sent, thinks, answers, done_last, multi, s.decisions, s.datagrams, s.garbage,
      s.synch, s.exit_reason.c_str());
  EXPECT_TRUE(s.synch);
  EXPECT_EQ(client.world().unum(), 11);
  EXPECT_EQ(answers, thinks);
  EXPECT_EQ(done_last, thinks);
  EXPECT_EQ(nul_terminated, answers);
  EXPECT_EQ(multi, 0);
  EXPECT_EQ(s.garbage, garbage_sent);
  EXPECT_NE(s.exit_reason.find("went away"), std::string::npos);
  EXPECT_GT(s.decisions, 400);

  // The decision log: one JSON object per decision, with the estimates and the action.
  std::ifstream in(log_dir + "/HELIOS_A-11.jsonl");
  int records = 0, with_ball = 0;
  std::string line;
  while (std::getline(in, line)) {
    const auto j = nlohmann::json::parse(line);
    ASSERT_TRUE(j.contains("self") && j.contains("ball") && j.contains("players") && j.contains("action"));
    // The schema of agent/decision-log.md, field by field.
    ASSERT_TRUE(j["t"].is_number_integer() && j["unum"] == 11 && j["side"].is_string() &&
                j["mode"].is_string());
    for (const char* k : {"x", "y", "vx", "vy", "body", "neck", "stamina", "effort", "sigma", "fix"})
      ASSERT_TRUE(j["self"][k].is_number()) << k << " in " << line;
    if (!j["ball"].is_null()) {
      for (const char* k : {"x", "y", "vx", "vy", "age", "vel_age", "sigma"})
        ASSERT_TRUE(j["ball"][k].is_number()) << k;
    }
    for (const auto& p : j["players"])
      ASSERT_TRUE(p["x"].is_number() && p["age"].is_number() && p["goalie"].is_boolean());
    ASSERT_TRUE(j["reach"].is_object() && j["dead"].is_array() && j["stuck"].is_boolean() &&
                j["comm"].is_boolean());
    ASSERT_TRUE(j["target"].is_null() || (j["target"].is_array() && j["target"].size() == 2u));
    ASSERT_TRUE(j["commands"].is_string());
    if (!j["ball"].is_null()) ++with_ball;
    ++records;
  }
  std::printf("decision log: %d records, %d with a ball estimate\n", records, with_ball);
  EXPECT_EQ(records, s.decisions);
  EXPECT_GT(with_ball, records / 2);

  // unison-wmreplay: the world model run again on the transcript, unchanged settings, gives the
  // live estimates record by record (self, ball, every player), garbage datagrams included, to the
  // log's resolution: the replay knows the commands from their sent text (a turn of 31.4157 deg,
  // what the server executes), the live player from the unrounded decision, which rarely moves a
  // logged figure by its last digit.
  const auto replayed = replay_world_model(log_dir + "/HELIOS_A-11.msgs", log_dir + "/replay");
  ASSERT_TRUE(replayed) << replayed.error().to_string();
  EXPECT_EQ(*replayed, records);
  std::ifstream live(log_dir + "/HELIOS_A-11.jsonl"), again(log_dir + "/replay/HELIOS_A-11.jsonl");
  std::string a, b;
  int compared = 0, differing = 0;
  while (std::getline(live, a) && std::getline(again, b)) {
    const auto ja = nlohmann::json::parse(a), jb = nlohmann::json::parse(b);
    for (const char* k : {"t", "mode", "self", "ball", "players", "commands"})
      if (!near_equal(ja[k], jb[k])) {
        if (++differing <= 3)
          ADD_FAILURE() << "record " << compared << " field " << k << ": " << ja[k] << " vs " << jb[k];
      }
    ++compared;
  }
  std::printf("world-model replay: %d records compared, %d fields differ\n", compared, differing);
  EXPECT_EQ(compared, records);
  EXPECT_EQ(differing, 0);
}

TEST(PlayerClient, InitErrorAndSilentServer) {
  auto formations = load_formation_set(std::string(UNISON_SOURCE_DIR) + "/formations");
  ASSERT_TRUE(formations);
  net::MemoryNetwork network;
  auto init_port = network.open("127.0.0.1", 6000);
  auto client_t = network.open("127.0.0.1", 0);
  std::thread server([&] {
    auto hello = (*init_port)->receive(std::chrono::milliseconds(3000));
    if (hello) (void)(*init_port)->send(hello->from, std::string("(error no_more_team_or_player)") + '\0');
  });
  PlayerOptions o;
  o.init_timeout_ms = 200;
  o.init_retries = 2;
  NullLogger log;
  PlayerClient client(**client_t, net::Endpoint{"127.0.0.1", 6000}, o, *formations, log);
  const auto r = client.connect();
  server.join();
  ASSERT_FALSE(r);
  std::printf("refused init: %s\n", r.error().to_string().c_str());
  EXPECT_NE(r.error().to_string().find("no_more_team_or_player"), std::string::npos);

  // Nobody answers at all: a clear error after the retries.
  auto lonely = network.open("127.0.0.1", 0);
  PlayerClient c2(**lonely, net::Endpoint{"127.0.0.1", 6999}, o, *formations, log);
  const auto r2 = c2.connect();
  ASSERT_FALSE(r2);
  std::printf("no server: %s\n", r2.error().to_string().c_str());
}

}  // namespace
}  // namespace unison
