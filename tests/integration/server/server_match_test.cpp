// unison-server end to end: a full 6000-cycle synch-mode match over UDP on 127.0.0.1 between two
// teams of 11 scripted clients, checked through the rcg it writes; and reproducibility (same
// mini::seed + same scripted clients => identical rcg bytes).
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <set>
#include <sstream>
#include <thread>
#include <vector>

#include "scripted_client.hpp"
#include "unison/logio/rcg.hpp"
#include "unison/model/pitch.hpp"
#include "unison/net/udp_transport.hpp"
#include "unison/server/server.hpp"

namespace unison {
namespace {

namespace fs = std::filesystem;
using server::Options;

std::unique_ptr<net::Transport> udp(std::uint16_t port = 0) {
  auto t = net::UdpTransport::open(net::UdpOptions{"127.0.0.1", port, 65536, false});
  if (!t) return nullptr;
  return std::make_unique<net::UdpTransport>(std::move(*t));
}

Options match_options(const fs::path& dir, int half_time_s, std::int64_t seed) {
  std::vector<std::string> args = {"server::synch_mode=true",      "server::auto_mode=true",
                                   "server::fullstate_l=true",     "server::fullstate_r=true",
                                   "server::kick_off_wait=10",     "server::text_logging=true",
                                   "server::nr_extra_halfs=0",     "server::penalty_shoot_outs=false",
                                   "server::game_log_dated=false", "server::text_log_dated=false"};
  args.push_back(fmt::format("server::half_time={}", half_time_s));
  args.push_back(fmt::format("server::game_log_dir={}", dir.string()));
  args.push_back(fmt::format("server::text_log_dir={}", dir.string()));
  args.push_back(fmt::format("mini::seed={}", seed));
  args.push_back("player::random_seed=42");
  std::vector<std::string_view> views(args.begin(), args.end());
  auto o = server::parse_command_line(std::span<const std::string_view>(views));
  EXPECT_TRUE(o) << (o ? "" : o.error().message);
  return *o;
}

struct MatchRun {
  std::string rcg_path;
  int score_l = 0, score_r = 0;
  int connected_at_end = 0;
  server::ServerStats stats;
  int min_thinks = 0;
  int clients_saw_time_over = 0;
};

/// Plays a whole match: the server on its own thread, 11 "TeamL" clients connected one after the
/// other (goalie first), then 11 "TeamR" clients (rcssserver's auto mode starts the right team
/// once the left one is in).
MatchRun play_match(const Options& o, std::chrono::system_clock::time_point start) {
  MatchRun run;
  SteadyClock clock;
  auto port = udp();
  if (!port) {
    ADD_FAILURE() << "cannot open the player port";
    return run;
  }
  server::Server srv(
      o, std::move(port), [] { return Expected<std::unique_ptr<net::Transport>>(udp()); }, clock);
  EXPECT_TRUE(srv.open_logs(start));
  const net::Endpoint ep = srv.player_endpoint();
  std::atomic<bool> abort{false};
  Expected<std::string> result = std::string{};
  std::thread server_thread([&] { result = srv.run([&] { return abort.load(); }); });

  std::vector<std::unique_ptr<test::ScriptedClient>> clients;
  for (const char* team : {"TeamL", "TeamR"}) {
    for (int i = 0; i < 11; ++i) {
      auto c = std::make_unique<test::ScriptedClient>(team, i == 0, ep);
      EXPECT_TRUE(c->connect()) << team << " client " << i;
      c->start();
      clients.push_back(std::move(c));
    }
  }
  server_thread.join();
  for (auto& c : clients) c->stop();
  EXPECT_TRUE(result) << (result ? "" : result.error().message);
  run.rcg_path = result ? *result : "";
  run.score_l = srv.match().team(Side::Left).score;
  run.score_r = srv.match().team(Side::Right).score;
  run.connected_at_end = srv.connected_players();
  run.stats = srv.stats();
  run.min_thinks = 1 << 30;
  for (auto& c : clients) {
    run.min_thinks = std::min(run.min_thinks, c->thinks());
    run.clients_saw_time_over += c->saw_time_over() ? 1 : 0;
  }
  return run;
}

/// What the checks need from the rcg.
struct RcgFacts : logio::RcgVisitor {
  std::vector<protocol::PlaymodeRecord> modes;
  std::vector<protocol::TeamRecord> teams;
  std::set<Cycle> show_times;
  std::map<Cycle, protocol::ShowBall> ball_at;  // first show of each time
  std::size_t players_in_last_show = 0;
  std::size_t msgs = 0;
  void on_playmode(const protocol::PlaymodeRecord& r, std::size_t) override { modes.push_back(r); }
  void on_team(const protocol::TeamRecord& r, std::size_t) override { teams.push_back(r); }
  void on_show(const protocol::ShowRecord& r, std::size_t) override {
    show_times.insert(r.time);
    ball_at.emplace(r.time, r.ball);  // keeps the first show of each time
    players_in_last_show = r.players.size();
  }
  void on_msg(const protocol::MsgRecord&, std::size_t) override { ++msgs; }
};

bool is_set_play_by_name(PlayMode m) {
  const std::string_view n = to_string(m);
  return n.starts_with("kick_in_") || n.starts_with("corner_kick_") || n.starts_with("goal_kick_") ||
         n.starts_with("free_kick_") || n.starts_with("kick_off_") || n.starts_with("indirect_free_kick_");
}

/// rcssserver's play-mode graph as our referee implements it. The rcg keeps one mode per show,
/// so a mode that lasted less than a step (drop_ball -> play_on) may be skipped.
bool legal(PlayMode from, PlayMode to, Cycle at, int half_cycles) {
  const std::string_view f = to_string(from), t = to_string(to);
  const bool half_boundary = at % half_cycles == 1 && at > 1;
  if (t.starts_with("kick_off_")) {
    if (from == PlayMode::BeforeKickOff) return true;
    if (half_boundary) return true;  // before_kick_off of the next half is not logged
    // after a goal the conceding side kicks off
    return (from == PlayMode::AfterGoalLeft && to == PlayMode::KickOffRight) ||
           (from == PlayMode::AfterGoalRight && to == PlayMode::KickOffLeft);
  }
  if (to == PlayMode::TimeOver) return at % half_cycles == 0;
  if (to == PlayMode::BeforeKickOff) return at % half_cycles == 0;
  if (from == PlayMode::PlayOn) return to != PlayMode::PlayOn;
  if (t == "goal_l" || t == "goal_r") return from == PlayMode::PlayOn || is_set_play_by_name(from);
  if (is_set_play_by_name(from)) {
    // taken (play_on), timed out (drop ball -> play_on), a fault, or straight out again
    return to == PlayMode::PlayOn || to == PlayMode::DropBall || t.starts_with("free_kick_fault_") ||
           is_set_play_by_name(to);
  }
  if (f.starts_with("free_kick_fault_")) return t.starts_with("free_kick_");
  // The referee's 30-cycle stoppages end in the other side's (indirect) free kick.
  if (f.starts_with("offside_") || f.starts_with("catch_fault_"))
    return t.starts_with("free_kick_") && f.back() != t.back();
  if (f.starts_with("back_pass_")) return t.starts_with("indirect_free_kick_") && f.back() != t.back();
  if (from == PlayMode::DropBall) return to == PlayMode::PlayOn;
  return false;
}

TEST(ServerMatchIntegration, FullSynchMatchOf6000CyclesBetweenTwoScriptedTeams) {
  const fs::path dir = fs::temp_directory_path() / fmt::format("unison_server_match_{}", ::getpid());
  fs::remove_all(dir);
  const Options o = match_options(dir, 300, 20261213);
  const auto t0 = std::chrono::steady_clock::now();
  const MatchRun run = play_match(o, std::chrono::system_clock::now());
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  ASSERT_FALSE(run.rcg_path.empty());
  ASSERT_TRUE(fs::exists(run.rcg_path)) << run.rcg_path;
  EXPECT_EQ(fs::path(run.rcg_path).filename().string(),
            fmt::format("TeamL_{}-vs-TeamR_{}.rcg", run.score_l, run.score_r));

  RcgFacts facts;
  auto summary = logio::read_rcg(run.rcg_path, facts);
  ASSERT_TRUE(summary) << summary.error().message;
  EXPECT_EQ(summary->version, 6);
  EXPECT_EQ(summary->server_params, 1u);
  EXPECT_EQ(summary->player_types, 18u);

  // 6000 cycles: a show for every time 1..6000 except 3000, which rcssserver 19 does not log
  // either (the half-time step ends in before_kick_off; fixtures/rcssserver-19/logs).
  EXPECT_EQ(summary->last_time, 6000);
  int missing = 0;
  for (Cycle t = 1; t <= 6000; ++t) missing += (facts.show_times.count(t) || t == 3000) ? 0 : 1;
  EXPECT_EQ(missing, 0);
  EXPECT_EQ(facts.show_times.count(3000), 0u);
  EXPECT_EQ(facts.players_in_last_show, 22u);

  // Both halves: kick_off_l at 1, kick_off_r at 3001, time_over at 6000.
  ASSERT_FALSE(facts.modes.empty());
  EXPECT_EQ(facts.modes.front().time, 1);
  EXPECT_EQ(facts.modes.front().mode, PlayMode::KickOffLeft);
  bool second_half = false, time_over = false;
  for (const auto& m : facts.modes) {
    if (m.time == 3001 && m.mode == PlayMode::KickOffRight) second_half = true;
    if (m.time == 6000 && m.mode == PlayMode::TimeOver) time_over = true;
  }
  EXPECT_TRUE(second_half);
  EXPECT_TRUE(time_over);

  // Every play-mode transition legal.
  int illegal = 0;
  for (std::size_t i = 1; i < facts.modes.size(); ++i) {
    if (!legal(facts.modes[i - 1].mode, facts.modes[i].mode, facts.modes[i].time, 3000)) {
      ++illegal;
      ADD_FAILURE() << "illegal transition " << to_string(facts.modes[i - 1].mode) << " -> "
                    << to_string(facts.modes[i].mode) << " at " << facts.modes[i].time;
    }
  }

  // Goals: each goal_x mode follows a show whose ball is wholly over that goal line between
  // the posts, and the final score is the number of goals.
  int goals_l = 0, goals_r = 0, goals_checked = 0;
  for (const auto& m : facts.modes) {
    if (m.mode != PlayMode::AfterGoalLeft && m.mode != PlayMode::AfterGoalRight) continue;
    const bool left_scored = m.mode == PlayMode::AfterGoalLeft;
    (left_scored ? goals_l : goals_r)++;
    // The goal mode is logged with the show of the step in which the ball crossed: the ball
    // lies wholly behind the goal line (|x| > 52.5 + ball_size) between the posts.
    auto it = facts.ball_at.find(m.time);
    ASSERT_NE(it, facts.ball_at.end());
    const protocol::ShowBall& b = it->second;
    const double line = Pitch::kHalfLength + o.server.ball_size;
    const bool crossed = left_scored ? b.x > line : b.x < -line;
    EXPECT_TRUE(crossed) << "goal at " << m.time << " with the ball at " << b.x << "," << b.y;
    EXPECT_LT(std::fabs(b.y), o.server.goal_width / 2.0);
    ++goals_checked;
  }
  // ... and conversely every show with the ball in a goal is a goal's show.
  std::set<Cycle> goal_times;
  for (const auto& m : facts.modes)
    if (m.mode == PlayMode::AfterGoalLeft || m.mode == PlayMode::AfterGoalRight) goal_times.insert(m.time);
  int crossings = 0;
  for (const auto& [t, b] : facts.ball_at) {
    if (std::fabs(b.x) <= Pitch::kHalfLength + o.server.ball_size ||
        std::fabs(b.y) >= o.server.goal_width / 2.0)
      continue;
    ++crossings;
    EXPECT_TRUE(goal_times.count(t)) << "ball in the goal at " << t << " without a goal";
  }
  EXPECT_EQ(crossings, goals_checked);
  EXPECT_EQ(goals_l, run.score_l);
  EXPECT_EQ(goals_r, run.score_r);
  ASSERT_FALSE(facts.teams.empty());
  EXPECT_EQ(facts.teams.back().teams.score_l, run.score_l);
  EXPECT_EQ(facts.teams.back().teams.score_r, run.score_r);

  EXPECT_EQ(run.connected_at_end, 22);
  EXPECT_EQ(run.stats.clients_gone, 0u);
  EXPECT_GE(run.min_thinks, 6000);
  EXPECT_EQ(run.clients_saw_time_over, 22);
  std::printf(
      "[ full match ] %zu shows, last time %d, %zu play-mode changes (%d illegal), score %d-%d (%d goals "
      "checked against the ball), %llu datagrams, %llu synch timeouts, fewest thinks per client %d, "
      "%.1f s wall\n",
      summary->shows, summary->last_time, facts.modes.size(), illegal, run.score_l, run.score_r,
      goals_checked, static_cast<unsigned long long>(run.stats.datagrams),
      static_cast<unsigned long long>(run.stats.synch_timeouts), run.min_thinks, wall);
  if (!std::getenv("UNISON_KEEP_LOGS")) fs::remove_all(dir);
}

std::string read_all(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

TEST(ServerMatchIntegration, SameSeedAndSameClientsGiveIdenticalRcgBytes) {
  const fs::path base = fs::temp_directory_path() / fmt::format("unison_server_repro_{}", ::getpid());
  fs::remove_all(base);
  const auto start = std::chrono::system_clock::from_time_t(1765600000);  // same header/result date
  std::vector<std::string> bytes;
  std::vector<std::string> scores;
  for (int i = 0; i < 3; ++i) {
    // runs 0 and 1: seed 7; run 2: seed 8 (must differ). One log directory for all, since its
    // name is in the logged server_param.
    const MatchRun run = play_match(match_options(base, 20, i < 2 ? 7 : 8), start);
    ASSERT_FALSE(run.rcg_path.empty());
    bytes.push_back(read_all(run.rcg_path));
    fs::rename(run.rcg_path, base / fmt::format("run{}.rcg", i));
    scores.push_back(fmt::format("{}-{}", run.score_l, run.score_r));
  }
  EXPECT_GT(bytes[0].size(), 100000u);
  EXPECT_EQ(bytes[0].size(), bytes[1].size());
  EXPECT_TRUE(bytes[0] == bytes[1]) << "same seed gave different rcg bytes";
  EXPECT_FALSE(bytes[0] == bytes[2]) << "another seed gave the same rcg";
  std::printf(
      "[ reproducibility ] 2 x 400-cycle matches on seed 7: %zu and %zu bytes, identical: %s (scores %s, "
      "%s); seed 8: %zu bytes, differs: %s\n",
      bytes[0].size(), bytes[1].size(), bytes[0] == bytes[1] ? "yes" : "no", scores[0].c_str(),
      scores[1].c_str(), bytes[2].size(), bytes[0] != bytes[2] ? "yes" : "no");
  if (!std::getenv("UNISON_KEEP_LOGS")) fs::remove_all(base);
}

}  // namespace
}  // namespace unison
