// librcsc (helios-base) debug-server logs read as decision logs: hand-written lines of both sides,
// with and without ball velocity, bad lines; real lines of helios-base 2 (left, h1 match) and 7
// (right, hR3 match) copied into tests/data/logstats/; and unison-logstats --wm-error on a .dcl
// written here in librcsc's own frame for the right team of the fixture match.

#include <gtest/gtest.h>

#include <unistd.h>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <string>

#include <nlohmann/json.hpp>

#include "unison/logstats/debug_client_log.hpp"
#include "unison/logstats/game.hpp"
#include "unison/logstats/wm_error.hpp"

using namespace unison;
using namespace unison::logstats;
namespace fs = std::filesystem;

namespace {
const std::string kData = std::string(UNISON_SOURCE_DIR) + "/tests/data/logstats";
const std::string kHeliosRcg =
    std::string(UNISON_FIXTURES_DIR) + "/rcssserver-19/logs/20261213053638-HELIOS_A_2-vs-HELIOS_B_2.rcg.gz";

std::string line(const std::string& time, const std::string& self, const std::string& ball) {
  return "%% debug [((debug (format-version 5)) (time " + time + ")" + self + ball +
         " (t 3 5 -1.69 6.33 (c \"u2p2v2(0 -0)f2,34\")) (message \"x|y\"))]";
}

fs::path temp_dir(const char* tag) {
  const fs::path dir = fs::temp_directory_path() / (std::string(tag) + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}
}  // namespace

TEST(DebugClientLog, LeftSideLineIsGlobalAsWritten) {
  auto r = parse_debug_client_line(
      line("99,0", " (s l 2 11 -2.48 -3.71 0.03 -0.03 5.4 -90 (c \"p1v1(0.026 -0.03)f1\"))",
           " (b 27.39 -0.89 0.1 -0.38 (c \"g1r3v2\"))"));
  ASSERT_TRUE(r) << r.error().message;
  EXPECT_EQ(r->t, 99);
  EXPECT_EQ(r->stopped, 0);
  EXPECT_EQ(r->side, Side::Left);
  EXPECT_EQ(r->unum, 2);
  EXPECT_FALSE(r->mode.has_value());
  ASSERT_TRUE(r->self);
  EXPECT_DOUBLE_EQ(r->self->x, -2.48);
  EXPECT_DOUBLE_EQ(r->self->y, -3.71);
  EXPECT_DOUBLE_EQ(r->self->vx, 0.03);
  EXPECT_DOUBLE_EQ(r->self->vy, -0.03);
  EXPECT_DOUBLE_EQ(r->self->body, 5.4);
  ASSERT_TRUE(r->ball);
  EXPECT_DOUBLE_EQ(r->ball->x, 27.39);
  EXPECT_DOUBLE_EQ(r->ball->y, -0.89);
  EXPECT_DOUBLE_EQ(r->ball->vx, 0.1);
  EXPECT_DOUBLE_EQ(r->ball->vy, -0.38);
  EXPECT_TRUE(r->ball_vel_known);
  EXPECT_EQ(r->ball->age, 3);  // r: cycles since seen (g = 1 includes heard balls)
  EXPECT_EQ(r->ball->vel_age, 2);
}

TEST(DebugClientLog, RightSideLineIsTurnedIntoTheGlobalFrame) {
  auto r = parse_debug_client_line(line("1115,0",
                                        " (s r 7 13 13.02 1.29 -0.2 0.1 91 36 (c \"p0v0(-0 0)f0|kick\"))",
                                        " (b 13.6 34.44 -0.01 0.47 (c \"g0r0v8\"))"));
  ASSERT_TRUE(r) << r.error().message;
  EXPECT_EQ(r->side, Side::Right);
  EXPECT_EQ(r->unum, 7);
  EXPECT_DOUBLE_EQ(r->self->x, -13.02);
  EXPECT_DOUBLE_EQ(r->self->y, -1.29);
  EXPECT_DOUBLE_EQ(r->self->vx, 0.2);
  EXPECT_DOUBLE_EQ(r->self->vy, -0.1);
  EXPECT_NEAR(r->self->body, -89.0, 1e-12);
  EXPECT_DOUBLE_EQ(r->ball->x, -13.6);
  EXPECT_DOUBLE_EQ(r->ball->y, -34.44);
  EXPECT_DOUBLE_EQ(r->ball->vx, 0.01);
  EXPECT_DOUBLE_EQ(r->ball->vy, -0.47);
  for (const auto& [in, out] : {std::pair{0.0, 180.0}, {-170.0, 10.0}, {180.0, 0.0}, {-90.0, 90.0}}) {
    auto b = parse_debug_client_line(
        line("5,0", " (s r 7 13 0 0 0 0 " + std::to_string(in) + " 0 (c \"p0\"))", ""));
    ASSERT_TRUE(b) << b.error().message;
    EXPECT_NEAR(b->self->body, out, 1e-9) << in;
    EXPECT_FALSE(b->ball);
  }
}

TEST(DebugClientLog, BallWithoutVelocityAndLineWithoutSelf) {
  auto r = parse_debug_client_line(line("116,0", " (s l 2 11 -2.52 -5.85 -0 -0 4 -50 (c \"p0v0(-0 -0)f0\"))",
                                        " (b 33.93 -2.02 (c \"g0r0v10\"))"));
  ASSERT_TRUE(r) << r.error().message;
  EXPECT_FALSE(r->ball_vel_known);
  EXPECT_DOUBLE_EQ(r->ball->x, 33.93);
  EXPECT_EQ(r->ball->age, 0);
  EXPECT_EQ(r->ball->vel_age, 10);
  auto stopped = parse_debug_client_line(line("128,2", "", " (b 56.55 -4.97 0 0 (c \"g0r0v0\"))"));
  ASSERT_TRUE(stopped) << stopped.error().message;
  EXPECT_EQ(stopped->stopped, 2);
  EXPECT_FALSE(stopped->self);
  EXPECT_EQ(stopped->side, Side::Neutral);
  EXPECT_TRUE(stopped->ball_vel_known);
}

TEST(DebugClientLog, BadLinesNameTheProblem) {
  const std::string self = " (s l 2 11 1 2 0 0 5 0 (c \"p0\"))";
  const std::pair<std::string, std::string> cases[] = {
      {"%% step 3", "not a '%% debug [' line"},
      {"%% debug [((debug (format-version 4)) (time 1,0))]", "format-version 4"},
      {"%% debug [((debug (format-version 5)) (s l 2))]", "(time T,S)"},
      {line("x,0", self, ""), "time: cycle"},
      {line("12", self, ""), "no ','"},
      {line("12,0", " (s x 2 11 1 2 0 0 5 0 (c \"p0\"))", ""), "self: side"},
      {line("12,0", " (s l 12 11 1 2 0 0 5 0 (c \"p0\"))", ""), "self: unum"},
      {line("12,0", " (s l 2 11 1 2 0 0 5 (c \"p0\"))", ""), "self: expected 6 numbers"},
      {line("12,0", self, " (b 1 2 3 (c \"g0r0v0\"))"), "ball: expected x y [vx vy]"},
      {line("12,0", self, " (b 1 2 (c \"g0v0\"))"), "ball: bad counters"},
      {line("12,0", self, " (b 1 2)"), "ball: no '(c"},
  };
  for (const auto& [text, want] : cases) {
    auto r = parse_debug_client_line(text);
    ASSERT_FALSE(r) << text;
    EXPECT_NE(r.error().message.find(want), std::string::npos) << text << " -> " << r.error().message;
  }
  std::printf("[dcl] %zu bad lines rejected with their problem named\n", std::size(cases));
}

TEST(DebugClientLog, FileNamesAndFileErrors) {
  EXPECT_TRUE(is_debug_client_log_name("HELIOS_base-7.dcl"));
  EXPECT_TRUE(is_debug_client_log_name("HELIOS_base-11.dcl.gz"));
  EXPECT_FALSE(is_debug_client_log_name("HELIOS_base-coach.dcl"));
  EXPECT_FALSE(is_debug_client_log_name("HELIOS_base-coach.dcl.gz"));
  EXPECT_FALSE(is_debug_client_log_name("Solo-7.jsonl.gz"));

  const fs::path dir = temp_dir("unison_dcl_files_");
  const std::string good = line("3,0", " (s r 4 0 1 2 0 0 0 0 (c \"p0\"))", " (b 5 6 (c \"g0r1v9\"))");
  {
    std::ofstream f(dir / "Team-4.dcl");
    f << "%% step 3\n"
      << good << "\n%% step 4\nnot a log line\n"
      << line("4,0", "", " (b 7 8 0.5 0 (c \"g0r0v0\"))") << "\n"
      << line("5,0", " (s r 5 0 1 2 0 0 0 0 (c \"p0\"))", "") << "\n"
      << "%% debug [((debug (format-version 5)) (time 6";  // cut while being written
  }
  auto log = read_any_decision_log((dir / "Team-4.dcl").string());
  ASSERT_TRUE(log) << log.error().to_string();
  EXPECT_EQ(log->source, DecisionSource::LibrcscDebugLog);
  EXPECT_EQ(log->team, "Team");
  EXPECT_EQ(log->side, Side::Right);
  EXPECT_EQ(log->unum, 4);
  ASSERT_EQ(log->records.size(), 2u);
  // The selfless line gets the log's player, and its ball is turned like the others.
  EXPECT_EQ(log->records[1].side, Side::Right);
  EXPECT_EQ(log->records[1].unum, 4);
  EXPECT_DOUBLE_EQ(log->records[1].ball->x, -7.0);
  EXPECT_DOUBLE_EQ(log->records[1].ball->vx, -0.5);
  EXPECT_DOUBLE_EQ(log->records[0].ball->y, -6.0);
  ASSERT_NE(log->at(4), nullptr);
  EXPECT_EQ(log->at(4)->line, 5u);
  ASSERT_EQ(log->warnings.size(), 3u);
  const std::string p = (dir / "Team-4.dcl").string();
  EXPECT_EQ(log->warnings[0].text, p + ":4: not a '%% debug [' line");
  EXPECT_EQ(log->warnings[1].text, p + ":6: record of r 5 in the log of r 4, skipped");
  EXPECT_NE(log->warnings[2].text.find(p + ":7: last line cut off ("), std::string::npos)
      << log->warnings[2].text;

  {
    std::ofstream f(dir / "Team-5.dcl");
    f << "%% step 1\ngarbage\n";
  }
  auto none = read_debug_client_log((dir / "Team-5.dcl").string());
  ASSERT_FALSE(none);
  EXPECT_NE(none.error().to_string().find("Team-5.dcl"), std::string::npos);
  EXPECT_NE(none.error().to_string().find("no librcsc debug records (1 bad line(s))"), std::string::npos)
      << none.error().to_string();
  auto missing = read_debug_client_log((dir / "Team-6.dcl").string());
  EXPECT_FALSE(missing);
  fs::remove_all(dir);
}

TEST(DebugClientLog, RealHeliosBaseLines) {
  // h1 match, HELIOS_base 2 on the left, cycles 114..128 (lines 229-260 of its log).
  auto left = read_debug_client_log(kData + "/HELIOS_base-2.dcl");
  ASSERT_TRUE(left) << left.error().to_string();
  EXPECT_TRUE(left->warnings.empty());
  EXPECT_EQ(left->team, "HELIOS_base");
  EXPECT_EQ(left->side, Side::Left);
  EXPECT_EQ(left->unum, 2);
  ASSERT_EQ(left->records.size(), 16u);
  std::size_t no_vel = 0, stopped = 0;
  for (const auto& r : left->records) {
    no_vel += r.ball && !r.ball_vel_known;
    stopped += r.stopped.value_or(0) > 0;
  }
  EXPECT_EQ(no_vel, 12u);
  EXPECT_EQ(stopped, 2u);
  // (time 114,0) (s l 2 11 -2.54 -5.83 -0 -0 3 50 ...) (b 33.96 -2.64 -0.42 -0.63 (c "g0r0v8"))
  const auto& a = left->records.front();
  EXPECT_EQ(a.t, 114);
  EXPECT_EQ(a.line, 2u);
  EXPECT_DOUBLE_EQ(a.self->x, -2.54);
  EXPECT_DOUBLE_EQ(a.self->y, -5.83);
  EXPECT_DOUBLE_EQ(a.self->body, 3.0);
  EXPECT_DOUBLE_EQ(a.ball->x, 33.96);
  EXPECT_DOUBLE_EQ(a.ball->vy, -0.63);
  EXPECT_EQ(a.ball->vel_age, 8);
  // (time 122,0) ... (b 37.76 -1.61 (c "g2r2v16")): no velocity
  const auto* c = left->at(122);
  ASSERT_NE(c, nullptr);
  EXPECT_FALSE(c->ball_vel_known);
  EXPECT_EQ(c->ball->age, 2);
  EXPECT_EQ(c->ball->vel_age, 16);
  // Two lines of cycle 128 in a stoppage (128,1 and 128,2): at() gives the last.
  EXPECT_EQ(left->at(128)->stopped, 2);
  EXPECT_DOUBLE_EQ(left->at(128)->self->x, -25.0);

  // hR3 match, HELIOS_base 7 on the right, cycles 1115..1118.
  auto right = read_debug_client_log(kData + "/HELIOS_base-7.dcl");
  ASSERT_TRUE(right) << right.error().to_string();
  EXPECT_EQ(right->side, Side::Right);
  ASSERT_EQ(right->records.size(), 4u);
  // (time 1115,0) (s r 7 13 13.02 1.29 -0 0 91 36 ...) (b 13.6 34.44 -0.01 0.47 (c "g0r0v8"))
  const auto& b = right->records.front();
  EXPECT_DOUBLE_EQ(b.self->x, -13.02);
  EXPECT_DOUBLE_EQ(b.self->y, -1.29);
  EXPECT_NEAR(b.self->body, -89.0, 1e-12);
  EXPECT_DOUBLE_EQ(b.ball->x, -13.6);
  EXPECT_DOUBLE_EQ(b.ball->y, -34.44);
  EXPECT_DOUBLE_EQ(b.ball->vx, 0.01);
  EXPECT_DOUBLE_EQ(b.ball->vy, -0.47);
  EXPECT_FALSE(right->at(1117)->ball_vel_known);
  std::printf("[dcl] real lines: left %zu records (%zu without ball velocity, %zu stopped), right %zu\n",
              left->records.size(), no_vel, stopped, right->records.size());
}

// The right team of the fixture match as librcsc would log it: own frame (x, y negated, body turned),
// self 0.5 m off, body 3 deg off, ball 0.2 m off when seen (r = 1), 9 m off when not (r = 8); every
// third line has no ball velocity; lines in stoppages (S > 0) are far off and must not count. A coach
// log and a left-side .jsonl lie beside it.
TEST(DebugClientLog, WmErrorOfALibrcscTeam) {
  auto game = load_game(kHeliosRcg);
  ASSERT_TRUE(game) << game.error().to_string();
  const fs::path dir = temp_dir("unison_dcl_wm_");
  std::size_t written = 0, seen = 0, seen_no_vel = 0;
  {
    std::ofstream f(dir / "HELIOS_B-7.dcl");
    std::ofstream coach(dir / "HELIOS_B-coach.dcl");
    coach << "%% step 1\nnot read\n";
    f << std::setprecision(10);
    for (const auto& fr : game->frames) {
      const auto& p = fr.players[static_cast<std::size_t>(slot_of(Side::Right, 7))];
      if (p.state == 0) continue;
      const bool play_on = fr.mode == PlayMode::PlayOn;
      const bool sees = fr.time % 4 != 0;
      const bool vel = fr.time % 3 != 0;
      if (play_on) {
        ++written;
        seen += sees;
        seen_no_vel += sees && !vel;
      }
      // True global -> librcsc's frame of a right-side player: negate, body + 180.
      const double off = play_on ? 0.0 : 30.0;
      const double body = p.body - 3.0 + 180.0;
      const double bx = fr.ball.x + (sees ? 0.2 : 9.0) + off;
      f << "%% step " << fr.time << "\n%% debug [((debug (format-version 5)) (time " << fr.time << ','
        << (play_on ? 0 : 1) << ") (s r 7 0 " << -p.x << ' ' << -(p.y - 0.5) + off << " 0 0 "
        << (body > 180 ? body - 360 : body) << " 0 (c \"p0v0f0\")) (b " << -bx << ' ' << -fr.ball.y;
      if (vel) f << ' ' << -fr.ball.vx << ' ' << -(fr.ball.vy + 0.1);
      f << " (c \"g0r" << (sees ? 1 : 8) << "v0\")))]\n";
    }
  }
  {
    std::ofstream f(dir / "HELIOS_A-3.jsonl");
    for (const auto& fr : game->frames) {
      if (fr.mode != PlayMode::PlayOn) continue;
      const auto& p = fr.players[static_cast<std::size_t>(slot_of(Side::Left, 3))];
      f << std::setprecision(10) << "{\"t\":" << fr.time << ",\"mode\":\"play_on\",\"side\":\"l\",\"unum\":3,"
        << "\"self\":{\"x\":" << p.x + 0.25 << ",\"y\":" << p.y << ",\"vx\":0,\"vy\":0,\"body\":" << p.body
        << "}}\n";
    }
  }
  const fs::path out = dir / "out.json";
  const std::string cmd = std::string(UNISON_LOGSTATS_BIN) + " " + kHeliosRcg +
                          " --wm-error --json --decisions " + dir.string() + " > " + out.string();
  ASSERT_EQ(std::system(cmd.c_str()), 0);
  std::ifstream in(out);
  const auto j = nlohmann::json::parse(in);
  ASSERT_EQ(j["wm_error"].size(), 2u) << j["wm_error"].dump();
  const auto& l = j["wm_error"][0];
  EXPECT_EQ(l["side"], "l");
  EXPECT_EQ(l["source"], "decision_log");
  EXPECT_NEAR(l["self_pos_m"]["mean"].get<double>(), 0.25, 1e-6);
  const auto& w = j["wm_error"][1];
  EXPECT_EQ(w["team"], "HELIOS_B");
  EXPECT_EQ(w["side"], "r");
  EXPECT_EQ(w["source"], "librcsc_debug_log");
  EXPECT_NEAR(w["self_pos_m"]["mean"].get<double>(), 0.5, 1e-6);
  EXPECT_NEAR(w["self_pos_m"]["max"].get<double>(), 0.5, 1e-6);
  EXPECT_NEAR(w["body_deg"]["max"].get<double>(), 3.0, 1e-6);
  EXPECT_NEAR(w["ball_pos_m"]["max"].get<double>(), 0.2, 1e-6);
  EXPECT_NEAR(w["ball_vel_m_per_cycle"]["max"].get<double>(), 0.1, 1e-6);
  const auto records = w["records"].get<double>();
  EXPECT_GT(records, 0.95 * static_cast<double>(written));
  EXPECT_LE(records, static_cast<double>(written));
  const auto ball_n = w["ball_pos_m"]["n"].get<std::size_t>();
  const auto vel_n = w["ball_vel_m_per_cycle"]["n"].get<std::size_t>();
  EXPECT_EQ(ball_n, vel_n + w["ball_seen_no_vel"].get<std::size_t>());
  EXPECT_NEAR(static_cast<double>(ball_n) / records, 0.75, 0.02);
  EXPECT_NEAR(w["ball_seen_no_vel"].get<double>() / static_cast<double>(ball_n), 1.0 / 3.0, 0.02);
  EXPECT_GT(w["ball_seen_no_vel"].get<double>(), 0.95 * static_cast<double>(seen_no_vel));

  // The text report marks the librcsc team and says how many ball records had no velocity.
  const std::string text_cmd = std::string(UNISON_LOGSTATS_BIN) + " " + kHeliosRcg +
                               " --wm-error --decisions " + dir.string() + " > " + (dir / "out.txt").string();
  ASSERT_EQ(std::system(text_cmd.c_str()), 0);
  std::ifstream tin(dir / "out.txt");
  std::string text((std::istreambuf_iterator<char>(tin)), std::istreambuf_iterator<char>());
  const std::string note = "(librcsc debug log; " + std::to_string(w["ball_seen_no_vel"].get<std::size_t>()) +
                           " ball records without velocity)";
  EXPECT_NE(text.find(note), std::string::npos) << text;
  std::printf(
      "[dcl-wm] %zu play_on lines written (%zu ball seen, %zu of them without velocity); compared %.0f: "
      "self %.4f m, ball pos n %zu, vel n %zu\n",
      written, seen, seen_no_vel, records, w["self_pos_m"]["mean"].get<double>(), ball_n, vel_n);
  fs::remove_all(dir);
}
