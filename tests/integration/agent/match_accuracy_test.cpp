// World-model accuracy over a real match: compares every decision-log record (the player's own
// estimates) with the server's ground truth in the rcg. The test plays its own short match
// (Unison vs Solo on unison-server, synch mode, 2 x 300 cycles); env UNISON_MATCH_DIR instead names
// a folder holding one played match (one .rcg and the players' *.jsonl[.gz] decision logs, directly
// or under logs/), e.g. a full game of scripts/match.sh.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>

#include "../coach/process.hpp"
#include "unison/geom/vec2.hpp"
#include "unison/logio/rcg.hpp"
#include "unison/logio/text_file.hpp"

namespace unison {
namespace {

namespace fs = std::filesystem;

struct Shows : logio::RcgVisitor {
  std::map<Cycle, std::pair<int, protocol::ShowRecord>> by_time;  // count of shows at that time, last one
  void on_show(const protocol::ShowRecord& r, std::size_t) override {
    auto& e = by_time[r.time];
    ++e.first;
    e.second = r;
  }
};

struct Series {
  std::vector<double> v;
  void add(double x) { v.push_back(x); }
  [[nodiscard]] double mean() const {
    double s = 0;
    for (double x : v) s += x;
    return v.empty() ? 0 : s / static_cast<double>(v.size());
  }
  [[nodiscard]] double p95() const {
    auto w = v;
    std::sort(w.begin(), w.end());
    return w.empty() ? 0 : w[std::min(w.size() - 1, w.size() * 95 / 100)];
  }
};

TEST(MatchAccuracy, DecisionLogsAgainstTheRcg) {
  const char* env = std::getenv("UNISON_MATCH_DIR");
  const fs::path played = fs::temp_directory_path() / ("unison_match_accuracy_" + std::to_string(getpid()));
  if (!env || !*env) {
    std::string why;
    ASSERT_TRUE(test::play_unison_vs_solo(
        played, {UNISON_SERVER_BIN, UNISON_PLAYER_BIN, UNISON_COACH_BIN, UNISON_SOURCE_DIR}, 30,
        std::chrono::minutes(5), why))
        << why;
  }
  const fs::path dir = env && *env ? fs::path(env) : played;
  std::string rcg;
  std::vector<fs::path> logs;
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    if (e.path().extension() == ".rcg" || e.path().string().ends_with(".rcg.gz")) rcg = e.path().string();
    if (e.path().extension() == ".jsonl" || e.path().string().ends_with(".jsonl.gz"))
      logs.push_back(e.path());
  }
  ASSERT_FALSE(rcg.empty()) << "no rcg in " << dir;
  ASSERT_FALSE(logs.empty()) << "no decision logs in " << dir;
  Shows shows;
  auto sum = logio::read_rcg(rcg, shows, logio::RcgReadOptions{false});
  ASSERT_TRUE(sum) << sum.error().to_string();
  Series self, body, ball, ball_near, ball_vel;
  long records = 0;
  for (const auto& path : logs) {
    auto in = logio::LineReader::open(path.string());
    ASSERT_TRUE(in) << in.error().to_string();
    while (const auto line = in->next()) {
      const auto j = nlohmann::json::parse(*line, nullptr, false);
      if (j.is_discarded() || j["mode"] != "play_on") continue;
      const auto it = shows.by_time.find(j["t"].get<Cycle>());
      if (it == shows.by_time.end() || it->second.first != 1) continue;  // stoppage: ambiguous time
      const auto& show = it->second.second;
      const Side side = j["side"] == "l" ? Side::Left : Side::Right;
      const auto me = std::find_if(show.players.begin(), show.players.end(), [&](const auto& p) {
        return p.id == PlayerId{side, j["unum"].get<Unum>()};
      });
      if (me == show.players.end()) continue;
      ++records;
      const auto& s = j["self"];
      const Vec2 est{s["x"].get<double>(), s["y"].get<double>()};
      self.add(est.dist({me->x, me->y}));
      body.add(std::fabs(Angle::normalize_deg(s["body"].get<double>() - me->body)));
      const auto& b = j["ball"];
      if (b.is_null() || b["age"].get<int>() > 3) continue;
      const Vec2 bp{b["x"].get<double>(), b["y"].get<double>()};
      const Vec2 tb{show.ball.x, show.ball.y};
      ball.add(bp.dist(tb));
      if (tb.dist(est) <= 20.0) ball_near.add(bp.dist(tb));
      ball_vel.add(Vec2{b["vx"].get<double>(), b["vy"].get<double>()}.dist({show.ball.vx, show.ball.vy}));
    }
  }
  std::printf(
      "match %s: %zu decision logs, %ld play_on records compared with %zu shows\n"
      "  self position error mean %.3f m p95 %.3f m; body error mean %.2f deg p95 %.2f deg\n"
      "  ball (seen <= 3 cycles, %zu) position error mean %.3f m p95 %.3f m; within 20 m (%zu) mean %.3f m; "
      "velocity error mean %.3f m/cycle\n",
      rcg.c_str(), logs.size(), records, shows.by_time.size(), self.mean(), self.p95(), body.mean(),
      body.p95(), ball.v.size(), ball.mean(), ball.p95(), ball_near.v.size(), ball_near.mean(),
      ball_vel.mean());
  ASSERT_GT(records, 1000);
  if (!env || !*env) fs::remove_all(played);
  EXPECT_LE(self.mean(), 0.25);
  EXPECT_LE(self.p95(), 0.6);
  EXPECT_LE(body.mean(), 2.0);
  EXPECT_LE(ball_near.mean(), 0.5);
  // Goals not met yet over all distances (ball 0.5 m, velocity 0.1 m/cycle): regression bounds.
  EXPECT_LE(ball.mean(), 1.0);
  EXPECT_LE(ball_vel.mean(), 0.5);
}

}  // namespace
}  // namespace unison
