// unison-logstats --wm-error on the real HELIOS match with a decision log written here: player l7
// believes itself 0.5 m above its true position, its body 3 deg off, and the ball 0.2 m off in x
// when it saw it (age 1) and 9 m off when it did not (age 8: not counted); the floor of its
// velocity error from the touches it could not hear of while it was far from the ball. Also the rcg's body
// angles and the comm_breakdown messages that GameLog now reads.

#include <gtest/gtest.h>

#include <unistd.h>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <string>

#include <nlohmann/json.hpp>

#include "unison/logio/text_file.hpp"
#include "unison/logstats/game.hpp"

using namespace unison;
using namespace unison::logstats;
namespace fs = std::filesystem;

namespace {
const std::string kHeliosRcg =
    std::string(UNISON_FIXTURES_DIR) + "/rcssserver-19/logs/20261213053638-HELIOS_A_2-vs-HELIOS_B_2.rcg.gz";
}

TEST(LogstatsWmError, ProgramAgainstConstructedDecisionLog) {
  auto game = load_game(kHeliosRcg);
  ASSERT_TRUE(game) << game.error().to_string();
  const fs::path dir = fs::temp_directory_path() / ("unison_logstats_wm_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  // The rcg with two breakdown windows, written as unison-server writes them.
  {
    auto in = logio::LineReader::open(kHeliosRcg);
    ASSERT_TRUE(in);
    std::ofstream out(dir / "game.rcg");
    int shows = 0;
    while (auto line = in->next()) {
      out << *line << "\n";
      if (line->starts_with("(show ") && ++shows == 10) out << "(msg 10 1 \"(comm_breakdown 10 250)\")\n";
      if (shows == 1200 && line->starts_with("(show "))
        out << "(msg 1200 1 \"(comm_breakdown 1200 1201)\")\n";
    }
  }
  auto with_bd = load_game((dir / "game.rcg").string());
  ASSERT_TRUE(with_bd);
  ASSERT_EQ(with_bd->breakdowns.size(), 2u);
  EXPECT_TRUE(with_bd->in_breakdown(250));
  EXPECT_FALSE(with_bd->in_breakdown(251));
  EXPECT_TRUE(with_bd->in_breakdown(1201));
  std::size_t bodies = 0;
  for (const auto& f : game->frames)
    for (const auto& p : f.players) bodies += p.state != 0 && p.body != 0.0F;
  EXPECT_GT(bodies, 100000u);  // body angles are read (22 players x ~6000 shows, few exactly 0)

  // The velocity within the player type's ball_vel_far_length: the rcg's player_type records say it.
  ASSERT_EQ(game->player_types.size(), 18u);
  const auto far_length = [&](const PlayerFrame& p) {
    return game->player_types.at(p.type).ball_vel_far_length;
  };
  EXPECT_DOUBLE_EQ(game->player_types[0].ball_vel_far_length, 20.0);
  // The floor's server parameters come from the rcg's server_param record.
  EXPECT_DOUBLE_EQ(game->server.audio_cut_dist, 50.0);
  EXPECT_DOUBLE_EQ(game->server.quantize_step, 0.1);
  EXPECT_DOUBLE_EQ(game->server.ball_decay, 0.94);
  std::size_t seen = 0, written = 0, near = 0, floor_records = 0;
  double floor_sum = 0;
  // rcssserver's state bits of a touch: KICK, TACKLE, CATCH, each without its FAULT bit (the
  // tackle and catch bits stay set for several steps: only a new one counts). A touch l7 cannot
  // hear of: HELIOS_B's, or its own team's beyond audio_cut_dist (50 m) of it.
  const auto unknowable_touch = [&](std::size_t i, const PlayerFrame& me) {
    for (int slot = 0; slot < kSlots; ++slot) {
      const auto s = static_cast<std::size_t>(slot);
      const PlayerFrame& q = game->frames[i].players[s];
      const std::uint32_t st = q.state, was = game->frames[i - 1].players[s].state;
      const bool touch = (st & 0x2 && !(st & 0x4)) || (st & 0x1000 && !(st & 0x2000) && !(was & 0x1000)) ||
                         (st & 0x10 && !(st & 0x20) && !(was & 0x10));
      if (touch && (slot >= kMaxPlayers || std::hypot(q.x - me.x, q.y - me.y) > 50.0)) return true;
    }
    return false;
  };
  {
    std::ofstream f(dir / "HELIOS_A-7.jsonl");
    f << std::setprecision(10);
    for (std::size_t i = 0; i < game->frames.size(); ++i) {
      const Frame& fr = game->frames[i];
      if (fr.mode != PlayMode::PlayOn) continue;
      const auto& p = fr.players[static_cast<std::size_t>(slot_of(Side::Left, 7))];
      const bool sees = fr.time % 4 != 0;
      seen += sees;
      const double dist = std::hypot(p.x - fr.ball.x, p.y - fr.ball.y);
      near += sees && dist <= far_length(p);
      // The floor: beyond 20 m, a touch in the step to this show that no say could carry to l7.
      if (sees && dist > far_length(p) && i > 0 && game->frames[i - 1].time == fr.time - 1 &&
          unknowable_touch(i, p)) {
        const BallFrame& prev = game->frames[i - 1].ball;
        floor_sum += std::min(std::hypot(fr.ball.vx - 0.94 * prev.vx, fr.ball.vy - 0.94 * prev.vy),
                              0.94 * 0.025 * dist);
        ++floor_records;
      }
      ++written;
      double body = p.body - 3.0;
      if (body < -180) body += 360;
      f << "{\"t\":" << fr.time << ",\"mode\":\"play_on\",\"side\":\"l\",\"unum\":7,\"self\":{\"x\":" << p.x
        << ",\"y\":" << p.y - 0.5 << ",\"vx\":0,\"vy\":0,\"body\":" << body
        << "},\"ball\":{\"x\":" << fr.ball.x + (sees ? 0.2 : 9.0) << ",\"y\":" << fr.ball.y
        << ",\"vx\":" << fr.ball.vx << ",\"vy\":" << fr.ball.vy + 0.1 << ",\"age\":" << (sees ? 1 : 8)
        << "}}\n";
    }
  }
  const fs::path out = dir / "out.json";
  const std::string cmd = std::string(UNISON_LOGSTATS_BIN) + " " + kHeliosRcg +
                          " --wm-error --json --decisions " + dir.string() + " > " + out.string();
  ASSERT_EQ(std::system(cmd.c_str()), 0);
  std::ifstream in(out);
  const auto j = nlohmann::json::parse(in);
  ASSERT_EQ(j["wm_error"].size(), 1u);
  const auto& w = j["wm_error"][0];
  EXPECT_EQ(w["team"], "HELIOS_A");
  EXPECT_EQ(w["version"], "unknown");
  EXPECT_NEAR(w["self_pos_m"]["mean"].get<double>(), 0.5, 1e-4);
  EXPECT_NEAR(w["body_deg"]["p95"].get<double>(), 3.0, 1e-3);
  EXPECT_NEAR(w["ball_pos_m"]["max"].get<double>(), 0.2, 1e-6);
  EXPECT_NEAR(w["ball_vel_m_per_cycle"]["mean"].get<double>(), 0.1, 1e-6);
  // The velocity error again for the records within ball_vel_far_length of the ball.
  EXPECT_NEAR(w["ball_vel_near_m_per_cycle"]["mean"].get<double>(), 0.1, 1e-6);
  ASSERT_GT(near, 100u);
  EXPECT_NEAR(w["ball_vel_near_m_per_cycle"]["n"].get<double>() / static_cast<double>(near), 1.0, 0.05);
  EXPECT_LT(w["ball_vel_near_m_per_cycle"]["n"].get<double>(), w["ball_vel_m_per_cycle"]["n"].get<double>());
  // The floor of the velocity error: the touches l7 could not hear of while far from the ball.
  ASSERT_GT(floor_records, 10u);
  EXPECT_NEAR(w["ball_vel_floor_m_per_cycle"]["records"].get<double>(), static_cast<double>(floor_records),
              0.05 * static_cast<double>(floor_records));
  EXPECT_NEAR(
      w["ball_vel_floor_m_per_cycle"]["mean"].get<double>() * w["ball_vel_m_per_cycle"]["n"].get<double>(),
      floor_sum, 0.05 * floor_sum);
  // Records compared = play_on records on a time with one show; of those 3/4 saw the ball.
  const auto records = w["records"].get<double>();
  EXPECT_GT(records, 0.95 * static_cast<double>(written));
  EXPECT_NEAR(w["ball_pos_m"]["n"].get<double>() / records, 0.75, 0.02);
  std::printf(
      "[wm-app] %zu records written (%zu with the ball seen), %.0f compared: self %.4f m, body p95 %.4f "
      "deg\n",
      written, seen, records, w["self_pos_m"]["mean"].get<double>(), w["body_deg"]["p95"].get<double>());
  fs::remove_all(dir);
}
