// CoachClient against a scripted server over the in-memory network: the server side replays what
// the real rcssserver 19 sent helios-base's coach (fixtures/rcssserver-19/transcripts/coach.txt.gz,
// without the server's answers to helios-base's own type changes), mixes in garbage, and answers
// the coach's (change_player_type U T) as rcssserver does (echo + ok, or a warning).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <thread>

#include "unison/coach/coach_client.hpp"
#include "unison/logio/text_file.hpp"
#include "unison/net/memory_transport.hpp"
#include "unison/protocol/server_messages.hpp"

namespace unison {
namespace {

std::vector<std::string> server_datagrams() {
  std::vector<std::string> out;
  auto r =
      logio::LineReader::open(std::string(UNISON_FIXTURES_DIR) + "/rcssserver-19/transcripts/coach.txt.gz");
  if (!r) return out;
  while (auto l = r->next()) {
    if (l->rfind("S> ", 0) != 0) continue;
    const auto close = l->find("] ");
    if (close == std::string_view::npos) continue;
    const std::string_view d = l->substr(close + 2);
    // helios-base's own changes and their answers are not ours.
    if (d.rfind("(change_player_type", 0) == 0 || d.rfind("(ok change_player_type", 0) == 0) continue;
    out.emplace_back(d);
  }
  return out;
}

// A coach datagram as rcssserver reads it: up to the NUL the coach must send.
std::string c_string(const std::string& d) { return d.substr(0, d.find('\0')); }

struct FakeServerLog {
  int thinks = 0, dones = 0, eye_on = 0, garbage_sent = 0, other = 0, unterminated = 0;
  std::vector<std::pair<Unum, int>> changes;  // accepted
  std::vector<Cycle> change_times;
  int refused = 0;
  bool kick_off_before_changes = false;
};

TEST(CoachClient, ReplayOfARealTranscriptAssignsTypesBeforeKickOff) {
  const auto dgrams = server_datagrams();
  ASSERT_GT(dgrams.size(), 1000u);
  net::MemoryNetwork network;
  auto init_port = network.open("127.0.0.1", 6002);
  auto coach_port = network.open("127.0.0.1", 0);
  auto client_t = network.open("127.0.0.1", 0);
  ASSERT_TRUE(init_port && coach_port && client_t);

  FakeServerLog fs;
  std::thread server([&] {
    auto hello = (*init_port)->receive(std::chrono::milliseconds(3000));
    if (!hello || hello->data != std::string("(init HELIOS_A (version 18))") + '\0') return;
    const net::Endpoint client = hello->from;
    Cycle time = 0;
    bool kicked_off = false;
    std::set<int> taken;
    auto handle = [&](const std::string& raw) {
      if (raw.empty() || raw.back() != '\0') ++fs.unterminated;  // rcssserver warns about these
      const std::string cmd = c_string(raw);
      auto reply = [&](const std::string& s) { (void)(*coach_port)->send(client, s + std::string(1, '\0')); };
      int u = 0, t = 0;
      if (cmd == "(done)") {
        ++fs.dones;
      } else if (cmd == "(eye on)") {
        ++fs.eye_on;
        reply("(ok eye on)");
      } else if (std::sscanf(cmd.c_str(), "(change_player_type %d %d)", &u, &t) == 2) {
        if (kicked_off) fs.kick_off_before_changes = true;
        if (taken.count(t) && t != 0) {
          ++fs.refused;
          reply("(warning max_of_that_type_on_field)");
          return;
        }
        taken.insert(t);
        fs.changes.emplace_back(u, t);
        fs.change_times.push_back(time);
        reply("(change_player_type " + std::to_string(u) + " " + std::to_string(t) + ")");
        reply("(ok change_player_type " + std::to_string(u) + " " + std::to_string(t) + ")");
      } else {
        ++fs.other;
      }
    };
    for (std::size_t i = 0; i < dgrams.size(); ++i) {
      const std::string& d = dgrams[i];
      int t = 0;
      if (std::sscanf(d.c_str(), "(see_global %d", &t) == 1) time = t;
      if (d.find("referee kick_off") != std::string::npos) kicked_off = true;
      (void)(*coach_port)->send(client, d + std::string(1, '\0'));
      if (i % 101 == 60) {  // garbage and truncated datagrams between the real ones
        (void)(*coach_port)->send(client, d.substr(0, d.size() / 2));
        (void)(*coach_port)->send(client, std::string("\x02\xfe(see_global 3 ((b) 1") + "junk");
        fs.garbage_sent += 2;
      }
      if (d == "(think)") {
        ++fs.thinks;
        // Everything the coach sends in this cycle, up to its (done).
        while (auto r = (*coach_port)->receive(std::chrono::milliseconds(2000))) {
          handle(r->data);
          if (c_string(r->data) == "(done)") break;
        }
      } else {
        while (auto r = (*coach_port)->try_receive()) handle(r->data);
      }
    }
  });

  const std::string log_dir = (std::filesystem::temp_directory_path() / "unison_coach_client_test").string();
  std::filesystem::remove_all(log_dir);
  auto f = load_formation(std::string(UNISON_SOURCE_DIR) + "/formations/normal.conf");
  ASSERT_TRUE(f) << f.error().to_string();
  CoachOptions o;
  o.team = "HELIOS_A";
  o.log_dir = log_dir;
  o.server_timeout_ms = 1500;
  NullLogger log;
  CoachClient coach(**client_t, net::Endpoint{"127.0.0.1", 6002}, o, role_demands(*f), log);
  ASSERT_TRUE(coach.connect());
  const CoachSummary s = coach.run();
  server.join();

  std::printf(
      "replayed %zu server datagrams + %d garbage: %d thinks, %d (done), %d (eye on), %d type changes "
      "accepted, %d refused, %d other; coach: %d see_global, %d datagrams, %d dropped, %d warnings, "
      "%d changes sent / %d confirmed, synch %d; exit: %s\n",
      dgrams.size(), fs.garbage_sent, fs.thinks, fs.dones, fs.eye_on, static_cast<int>(fs.changes.size()),
      fs.refused, fs.other, s.see_globals, s.datagrams, s.garbage, s.warnings, s.changes_sent, s.changes_ok,
      s.synch, s.exit_reason.c_str());
  EXPECT_EQ(coach.side(), Side::Left);
  EXPECT_TRUE(s.synch);
  EXPECT_GE(fs.eye_on, 1);
  EXPECT_EQ(fs.dones, fs.thinks);
  EXPECT_EQ(s.thinks, fs.thinks);
  EXPECT_EQ(s.garbage, fs.garbage_sent);
  EXPECT_EQ(fs.other, 0);
  EXPECT_EQ(fs.unterminated, 0);
  EXPECT_EQ(fs.refused, 0);
  EXPECT_FALSE(fs.kick_off_before_changes);
  ASSERT_EQ(fs.changes.size(), 11u);
  for (Cycle t : fs.change_times) EXPECT_EQ(t, 0);
  std::set<int> types;
  for (const auto& [u, t] : fs.changes) {
    if (u != 1) {
      EXPECT_NE(t, 0);
    }
    types.insert(t);
    EXPECT_EQ(coach.team().type[u - 1], t);  // confirmed by the server's echo
  }
  EXPECT_EQ(types.size(), 11u);
  EXPECT_EQ(s.changes_ok, 11);
  EXPECT_EQ(coach.team().type[0], 0);
  EXPECT_EQ(coach.time(), 500);
  EXPECT_EQ(coach.play_mode(), PlayMode::PlayOn);
  EXPECT_NE(s.exit_reason.find("went away"), std::string::npos);
  // The goalie keeps type 0, then the centre forward picks, as in helios-base.
  EXPECT_EQ(fs.changes[0], (std::pair<Unum, int>{1, 0}));
  EXPECT_EQ(fs.changes[1].first, 11);

  // The record of the assignment.
  std::ifstream in(log_dir + "/HELIOS_A-coach.json");
  ASSERT_TRUE(in.good());
  const auto j = nlohmann::json::parse(in);
  EXPECT_EQ(j["types"].size(), 18u);
  EXPECT_EQ(j["roles"].size(), 11u);
  EXPECT_EQ(j["changes"].size(), 11u);
}

TEST(CoachClient, WaitsForTheTeamThenAssignsLateComersAndRespectsRefusals) {
  // A hand-made server: 3 types, pt_max 1, only players 1, 9, 10, 11 on the field at first.
  net::MemoryNetwork network;
  auto client_t = network.open("127.0.0.1", 0);
  ASSERT_TRUE(client_t);
  NullLogger log;
  CoachOptions o;
  o.team = "T";
  o.wait_cycles = 3;
  CoachClient coach(**client_t, net::Endpoint{"127.0.0.1", 6002}, o, default_role_demands(), log);
  auto feed = [&](const std::string& s) { return coach.handle_datagram(s); };
  EXPECT_TRUE(feed("(init r ok)"));
  ServerParams sp;
  PlayerParams pp;
  pp.player_types = 3;
  EXPECT_TRUE(feed(protocol::serialize(sp, 18)));
  EXPECT_TRUE(feed(protocol::serialize(pp)));
  PlayerType fast = PlayerType::default_type(sp), stamina = fast;
  fast.id = 1;
  fast.player_decay = 0.45;
  fast.dash_power_rate = 0.0058;
  fast.stamina_inc_max = 40;
  stamina.id = 2;
  stamina.stamina_inc_max = 52;
  stamina.extra_stamina = 90;
  stamina.dash_power_rate = 0.0052;
  stamina.player_decay = 0.45;
  for (const auto& t : {PlayerType::default_type(sp), fast, stamina})
    EXPECT_TRUE(feed(protocol::serialize(t, 18)));
  const std::string players =
      R"(((p "T" 1 goalie) -50 0 0 0 0 0) ((p "T" 9) -1 -10 0 0 0 0) ((p "T" 10) -1 10 0 0 0 0) ((p "T" 11) -1 0 0 0 0 0) ((p "Other" 11) 1 0 0 0 0 0))";
  EXPECT_EQ(coach.side(), Side::Right);
  for (int i = 0; i < 2; ++i) EXPECT_TRUE(feed("(see_global 0 ((b) 0 0 0 0) " + players + ")"));
  EXPECT_FALSE(coach.assignment());  // waiting for the rest of the team
  EXPECT_TRUE(feed("(see_global 0 ((b) 0 0 0 0) " + players + ")"));
  ASSERT_TRUE(coach.assignment());
  // The goalie claims type 0, the centre forward picks first and gets the fast type, the first
  // side forward the last one; the other side forward finds no type left.
  const auto& a = *coach.assignment();
  ASSERT_EQ(a.changes.size(), 3u);
  EXPECT_EQ(a.changes[0].unum, 1);
  EXPECT_EQ(a.changes[0].type, 0);
  EXPECT_EQ(a.changes[1].unum, 11);
  EXPECT_EQ(a.changes[1].type, 1);
  EXPECT_EQ(a.changes[2].unum, 9);
  EXPECT_EQ(a.changes[2].type, 2);
  const int expected = 3;
  // The server refuses one (as rcssserver would if the type were taken): the coach counts it and
  // does not retry in a loop.
  EXPECT_TRUE(feed("(ok change_player_type 11 1)"));
  EXPECT_TRUE(feed("(warning max_of_that_type_on_field)"));
  // A late-comer at time 0 (the defensive half): no type left, nothing sent.
  EXPECT_TRUE(feed("(see_global 0 ((b) 0 0 0 0) ((p \"T\" 6) -10 0 0 0 0 0) " + players + ")"));
  EXPECT_EQ(coach.summary().changes_sent, expected);
  EXPECT_TRUE(feed("(hear 0 referee kick_off_l)"));
  EXPECT_TRUE(feed("(hear 1 referee play_on)"));
  EXPECT_TRUE(feed("(see_global 1 ((b) 0 0 0 0) " + players + ")"));
  EXPECT_FALSE(feed("(see_global"));
  EXPECT_FALSE(feed(std::string("\0\0\0", 3)));
  EXPECT_FALSE(feed(std::string(9000, '(')));
  EXPECT_EQ(coach.summary().changes_sent, expected);  // nothing after the kick-off
  EXPECT_EQ(coach.summary().changes_ok, 1);
  EXPECT_EQ(coach.summary().warnings, 1);
  EXPECT_EQ(coach.team().type[10], 1);
  EXPECT_EQ(coach.play_mode(), PlayMode::PlayOn);
  std::printf("hand-made server: %d changes sent, %d confirmed, %d warnings, %d dropped\n",
              coach.summary().changes_sent, coach.summary().changes_ok, coach.summary().warnings,
              coach.summary().garbage);
}

TEST(CoachClient, NeverCrashesOnAnyDatagramOfTheTranscriptsOrTheirMutations) {
  net::MemoryNetwork network;
  auto client_t = network.open("127.0.0.1", 0);
  ASSERT_TRUE(client_t);
  NullLogger log;
  CoachOptions o;
  o.team = "HELIOS_A";
  CoachClient coach(**client_t, net::Endpoint{"127.0.0.1", 6002}, o, default_role_demands(), log);
  std::uint64_t state = 12345;  // a fixed LCG: the same mutations every run
  auto next = [&] {
    state = state * 6364136223846793005ULL + 1442695040888963407ULL;
    return static_cast<std::uint32_t>(state >> 33);
  };
  int fed = 0, mutated = 0;
  for (const char* name : {"coach", "player", "goalie", "trainer"}) {
    auto r = logio::LineReader::open(std::string(UNISON_FIXTURES_DIR) + "/rcssserver-19/transcripts/" + name +
                                     ".txt.gz");
    ASSERT_TRUE(r) << name;
    while (auto l = r->next()) {
      const auto close = l->find("] ");
      if (l->size() < 3 || close == std::string_view::npos) continue;
      std::string d(l->substr(close + 2));
      coach.handle_datagram(d);
      ++fed;
      if (next() % 4 == 0 && !d.empty()) {  // flip, cut or duplicate bytes
        std::string m = d;
        for (int k = 0; k < 3; ++k) {
          const std::size_t at = next() % m.size();
          switch (next() % 3) {
            case 0: m[at] = static_cast<char>(next() & 0xff); break;
            case 1: m.resize(at + 1); break;
            default: m.insert(at, m.substr(at, std::min<std::size_t>(7, m.size() - at))); break;
          }
        }
        coach.handle_datagram(m);
        ++mutated;
      }
    }
  }
  std::printf(
      "fed %d transcript datagrams and %d mutations: %d parsed, %d dropped as garbage, %d changes sent\n",
      fed, mutated, coach.summary().datagrams - coach.summary().garbage, coach.summary().garbage,
      coach.summary().changes_sent);
  EXPECT_EQ(coach.summary().datagrams, fed + mutated);
  EXPECT_GT(coach.summary().garbage, 0);
}

TEST(CoachClient, InitRefusedAndNoServer) {
  net::MemoryNetwork network;
  auto init_port = network.open("127.0.0.1", 6002);
  auto client_t = network.open("127.0.0.1", 0);
  std::thread server([&] {
    auto hello = (*init_port)->receive(std::chrono::milliseconds(3000));
    if (hello) (void)(*init_port)->send(hello->from, std::string("(error no_such_team)") + '\0');
  });
  NullLogger log;
  CoachOptions o;
  o.init_timeout_ms = 200;
  o.init_retries = 2;
  CoachClient coach(**client_t, net::Endpoint{"127.0.0.1", 6002}, o, default_role_demands(), log);
  const auto r = coach.connect();
  server.join();
  ASSERT_FALSE(r);
  std::printf("refused init: %s\n", r.error().to_string().c_str());
  EXPECT_NE(r.error().to_string().find("no_such_team"), std::string::npos);

  CoachClient lonely(**client_t, net::Endpoint{"127.0.0.1", 6999}, o, default_role_demands(), log);
  const auto r2 = lonely.connect();
  ASSERT_FALSE(r2);
  std::printf("no server: %s\n", r2.error().to_string().c_str());
  EXPECT_NE(r2.error().to_string().find("no reply"), std::string::npos);
}

}  // namespace
}  // namespace unison
