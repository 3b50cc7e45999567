// unison::passstats: the pass-match quotient and the go2ball statistics on decision logs written
// here, whose true values are known by construction -- on the real HELIOS rcssserver-19 match
// (its passes come from logstats' detection) and on hand-built games -- plus the statistics of
// runs (mean, Student-t interval, Wilson interval, W/D/L) and the two programs on files.

#include <gtest/gtest.h>

#include <unistd.h>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <tuple>
#include <vector>

#include <nlohmann/json.hpp>

#include "unison/logio/text_file.hpp"
#include "unison/logstats/decision_log.hpp"
#include "unison/logstats/events.hpp"
#include "unison/logstats/game.hpp"
#include "unison/logstats/wm_error.hpp"
#include "unison/passstats/passstats.hpp"
#include "unison/passstats/summary.hpp"

using namespace unison;
using namespace unison::logstats;
using namespace unison::passstats;
namespace fs = std::filesystem;

namespace {

const std::string kFixtures = UNISON_FIXTURES_DIR;
const std::string kHeliosRcg =
    kFixtures + "/rcssserver-19/logs/20261213053638-HELIOS_A_2-vs-HELIOS_B_2.rcg.gz";
const std::string kHeliosRcl =
    kFixtures + "/rcssserver-19/logs/20261213053638-HELIOS_A_2-vs-HELIOS_B_2.rcl.gz";

fs::path temp_dir(const std::string& name) {
  const fs::path p =
      fs::temp_directory_path() / ("unison_passstats_test_" + std::to_string(::getpid())) / name;
  fs::remove_all(p);
  fs::create_directories(p);
  return p;
}

std::string fmt_dir(std::size_t i) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%03zu", i + 1);
  return buf;
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  return {std::istreambuf_iterator<char>(in), {}};
}

/// Decision records of one team, (unum, t) -> task and partner; written as jsonl files.
struct Plan {
  Side side = Side::Left;
  std::map<std::pair<Unum, Cycle>, std::pair<std::string, int>> slots;  // partner 0 = null
  std::map<std::pair<Unum, Cycle>, bool> stuck;
  std::map<std::pair<Unum, Cycle>, std::string> assignment;  // raw JSON array
  bool free(Unum u, Cycle t) const { return !slots.count({u, t}); }
  void set(Unum u, Cycle t, const std::string& task, int partner = 0) { slots[{u, t}] = {task, partner}; }
  /// One file per player, a record for every t in [t0, t1] (`filler` where nothing was set).
  void write(const fs::path& dir, const std::string& team, Cycle t0, Cycle t1,
             const std::string& filler = "gohome") const {
    for (Unum u = 1; u <= kMaxPlayers; ++u) {
      std::ofstream f(dir / (team + "-" + std::to_string(u) + ".jsonl"));
      for (Cycle t = t0; t <= t1; ++t) {
        const auto it = slots.find({u, t});
        const std::string task = it == slots.end() ? filler : it->second.first;
        const int partner = it == slots.end() ? 0 : it->second.second;
        f << "{\"t\":" << t << ",\"mode\":\"play_on\",\"side\":\"" << side_char(side) << "\",\"unum\":" << u
          << ",\"strategy\":\"paper\",\"comm\":true,\"action\":\"x\",\"task\":\"" << task
          << "\",\"partner\":" << (partner ? std::to_string(partner) : "null");
        if (const auto s = stuck.find({u, t}); s != stuck.end())
          f << ",\"stuck\":" << (s->second ? "true" : "false");
        if (const auto a = assignment.find({u, t}); a != assignment.end())
          f << ",\"assignment\":" << a->second;
        f << ",\"players\":[{\"side\":\"l\",\"unum\":3,\"x\":1,\"y\":2,\"age\":0}],\"commands\":\"(turn "
             "0)\"}\n";
      }
    }
  }
};

std::vector<DecisionLog> read_all(const fs::path& dir) {
  std::vector<DecisionLog> out;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.path().extension() == ".jsonl") {
      auto l = read_decision_log(e.path().string());
      EXPECT_TRUE(l) << (l ? "" : l.error().to_string());
      if (l) out.push_back(std::move(*l));
    }
  return out;
}

}  // namespace

// ------------------------------------------------------------ the real match, constructed logs

namespace {

/// What each selected pass of the real match is made into (the logs are built from it).
enum class Scenario { AtT, AtTMinus1, AtTPlus1, AtTPlus2, Nobody, Other, Both, Dribble, WrongPasser };
constexpr int kScenarios = 9;

struct Expected_ {
  long passes = 0, planned = 0, matched = 0, nobody = 0, other = 0, several = 0, unplanned = 0;
  long planned_bd = 0, matched_bd = 0;
};

}  // namespace

TEST(PassMatchHelios, QuotientKnownByConstruction) {
  auto game = load_game(kHeliosRcg, kHeliosRcl);
  ASSERT_TRUE(game) << game.error().to_string();
  const auto touches = detect_touches(*game);
  const auto events = extract_events(*game, touches);
  std::vector<Event> passes;
  for (const auto& e : events)
    if (e.type == EventType::Pass && e.from.side == Side::Left) passes.push_back(e);
  ASSERT_GT(passes.size(), 60u);
  // A breakdown window over the first part of the match (the rcg has none: added here).
  const Cycle bd_end = passes[passes.size() / 4].time1;
  game->breakdowns.push_back({1, bd_end});

  // The play_on cycles (last show of the time is play_on): only there the go2ball figures count.
  std::set<Cycle> play_on;
  for (std::size_t k = 0; k < game->frames.size(); ++k)
    if ((k + 1 == game->frames.size() || game->frames[k + 1].time != game->frames[k].time) &&
        game->frames[k].mode == PlayMode::PlayOn)
      play_on.insert(game->frames[k].time);
  long handling_slots = 0;  // constructed pass2player / dribble records on play_on cycles
  Plan plan;
  Expected_ want;
  int selected = 0;
  std::map<Scenario, int> per_scenario;
  for (std::size_t i = 0; i < passes.size(); ++i) {
    const Event& p = passes[i];
    const Cycle t = p.time1;
    ++want.passes;
    // Selected: at least 4 cycles from the team's neighbouring passes, so no two constructions touch.
    const bool sep =
        (i == 0 || t - passes[i - 1].time1 >= 4) && (i + 1 == passes.size() || passes[i + 1].time1 - t >= 4);
    if (!sep) {
      ++want.unplanned;  // the passer's record at t is the filler (gohome)
      continue;
    }
    const auto sc = static_cast<Scenario>(selected++ % kScenarios);
    ++per_scenario[sc];
    const Unum a = p.from.unum;
    // The chosen receiver: the real one for a completed pass, else a teammate.
    const Unum r = p.to.side == Side::Left ? p.to.unum : (a % 10) + 2;
    Unum o = 2;  // another teammate, neither passer nor receiver
    while (o == a || o == r) ++o;
    const bool bd = game->in_breakdown(t);
    handling_slots += play_on.count(t);
    if (sc == Scenario::Dribble) {
      plan.set(a, t, "dribble");
      ++want.unplanned;
      continue;
    }
    plan.set(a, t, "pass2player", r);
    ++want.planned;
    want.planned_bd += bd;
    bool matched = false;
    switch (sc) {
      case Scenario::AtT:
        plan.set(r, t, "receive_pass", a);
        matched = true;
        break;
      case Scenario::AtTMinus1:
        plan.set(r, t - 1, "receive_pass", a);
        matched = true;
        break;
      case Scenario::AtTPlus1:
        plan.set(r, t + 1, "receive_pass", a);
        matched = true;
        break;
      case Scenario::AtTPlus2:
        plan.set(r, t + 2, "receive_pass", a);
        ++want.nobody;
        break;
      case Scenario::Nobody: ++want.nobody; break;
      case Scenario::Other:
        plan.set(o, t, "receive_pass", a);
        ++want.other;
        break;
      case Scenario::Both:
        plan.set(r, t, "receive_pass", a);
        plan.set(o, t + 1, "receive_pass", a);
        matched = true;
        ++want.several;
        break;
      case Scenario::WrongPasser:
        plan.set(r, t, "receive_pass", o);
        ++want.nobody;
        break;
      case Scenario::Dribble: break;
    }
    want.matched += matched;
    want.matched_bd += matched && bd;
  }
  ASSERT_GE(selected, 3 * kScenarios);
  const fs::path dir = temp_dir("helios");
  plan.write(dir, game->left_name, 0, game->frames.back().time);
  const auto logs = read_all(dir);
  ASSERT_EQ(logs.size(), 11u);

  const GameResult g = analyse_game(*game, events, logs);
  const TeamResult& L = g.teams[0];
  EXPECT_EQ(L.name, "HELIOS_A");
  EXPECT_EQ(L.goals, 2);
  EXPECT_EQ(g.teams[1].goals, 2);
  EXPECT_EQ(L.strategy, "paper");
  EXPECT_EQ(L.pass.passes, want.passes);
  EXPECT_EQ(L.pass.planned, want.planned);
  EXPECT_EQ(L.pass.matched, want.matched);
  EXPECT_EQ(L.pass.nobody, want.nobody);
  EXPECT_EQ(L.pass.other_expected, want.other);
  EXPECT_EQ(L.pass.several, want.several);
  EXPECT_EQ(L.pass.unplanned, want.unplanned);
  EXPECT_EQ(L.pass.no_record, 0);
  EXPECT_EQ(L.pass.planned_breakdown, want.planned_bd);
  EXPECT_EQ(L.pass.matched_breakdown, want.matched_bd);
  EXPECT_EQ(L.pass.completed + L.pass.failed, L.pass.passes);
  EXPECT_GT(want.planned_bd, 0);
  EXPECT_LT(want.planned_bd, want.planned);
  EXPECT_EQ(g.teams[1].logs, 0);  // no logs of HELIOS_B: no figures for it
  EXPECT_EQ(g.teams[1].pass.passes, 0);
  std::printf(
      "[helios] %ld left passes (%ld completed), %d constructed: planned %ld, matched %ld (%.1f%%), nobody "
      "%ld, "
      "other %ld, several %ld, unplanned %ld; in the breakdown window %ld/%ld\n",
      L.pass.passes, L.pass.completed, selected, L.pass.planned, L.pass.matched, 100 * L.pass.quotient(),
      L.pass.nobody, L.pass.other_expected, L.pass.several, L.pass.unplanned, L.pass.matched_breakdown,
      L.pass.planned_breakdown);
  // Every play_on cycle had a record (gohome) for all 11: no ball handling at all, except the
  // constructed pass2player / dribble cycles, each one cycle long.
  EXPECT_EQ(L.go.missing, 0);
  EXPECT_EQ(L.go.runs, handling_slots);
  EXPECT_EQ(L.go.run_cycles, L.go.runs);

  // The window: with --window 0 only the exact-cycle constructions match.
  AnalysisOptions w0;
  w0.window = 0;
  const GameResult g0 = analyse_game(*game, events, logs, w0);
  EXPECT_EQ(g0.teams[0].pass.matched, per_scenario[Scenario::AtT] + per_scenario[Scenario::Both]);
}

// ------------------------------------------------------------ hand-built games

namespace {

GameLog play_on_game(int n) {
  GameLog g;
  g.left_name = "L";
  g.right_name = "R";
  for (int i = 0; i < n; ++i) {
    Frame f;
    f.time = i;
    f.mode = PlayMode::PlayOn;
    for (auto& p : f.players) p.state = 0x1;
    g.frames.push_back(f);
  }
  return g;
}

}  // namespace

TEST(Go2BallHand, SharesRunsAndStuckKnownByConstruction) {
  // 100 play_on cycles 0..99 except 40..49 (a free kick): 90 play_on cycles.
  GameLog game = play_on_game(100);
  for (int t = 40; t < 50; ++t) game.frames[static_cast<std::size_t>(t)].mode = PlayMode::FreeKickLeft;
  Plan plan;
  // Player 9 handles the ball 0..19 (go2ball 0..9, dribble 10..19): one 20-cycle handling run,
  // one 10-cycle go2ball run. Player 7 goes for it too at 5..9 (two go2ball players: 5 cycles).
  for (int t = 0; t < 10; ++t) plan.set(9, t, "go2ball");
  for (int t = 10; t < 20; ++t) plan.set(9, t, "dribble");
  for (int t = 5; t < 10; ++t) plan.set(7, t, "go2ball");
  // 20..29: nobody. 30..59: player 4 go2ball, interrupted by the free kick 40..49 (not play_on):
  // runs 30..39 and 50..59, both 10 cycles.
  for (int t = 30; t < 60; ++t) plan.set(4, t, "go2ball");
  // 60..99: player 2 shoot2goal 60..61, pass2player 62, then clear_ball 63..69 (one 10-cycle
  // handling run, no go2ball); 70..99 player 3 go2ball (30 cycles), stuck from 90 on; 95..99 its
  // teammate 5 assigns it go2ball (5 cycles), and 6 goes for the ball itself 97..99 (>1).
  plan.set(2, 60, "shoot2goal");
  plan.set(2, 61, "shoot2goal");
  plan.set(2, 62, "pass2player", 8);
  for (int t = 63; t < 70; ++t) plan.set(2, t, "clear_ball");
  for (int t = 70; t < 100; ++t) plan.set(3, t, "go2ball");
  for (int t = 90; t < 100; ++t) plan.stuck[{3, t}] = true;
  for (int t = 95; t < 100; ++t)
    plan.assignment[{5, t}] = R"([{"unum":3,"task":"go2ball","partner":null,"cost":4}])";
  for (int t = 97; t < 100; ++t) plan.set(6, t, "go2ball");
  const fs::path dir = temp_dir("go2ball");
  plan.write(dir, "L", 0, 99, "offer4pass");
  const auto logs = read_all(dir);
  const GameResult g = analyse_game(game, {}, logs);
  const Go2BallStats& s = g.teams[0].go;
  EXPECT_EQ(s.cycles, 90);
  // Handling players per play_on cycle: 0..4 one, 5..9 two, 10..19 one, 20..29 none, 30..39 one,
  // 50..59 one, 60..69 one, 70..96 one, 97..99 two.
  EXPECT_EQ(s.handling[0], 10);
  EXPECT_EQ(s.handling[2], 5 + 3);
  EXPECT_EQ(s.handling[1], 90 - 10 - 8);
  // go2ball alone: 10..19 (dribble) and 60..69 are 0 too.
  EXPECT_EQ(s.go2ball[0], 30);
  EXPECT_EQ(s.go2ball[2], 8);
  // Handling runs: p9 20, p7 5, p4 10 + 10, p2 10, p3 30, p6 3 -> 7 runs, 88 cycles.
  EXPECT_EQ(s.runs, 7);
  EXPECT_EQ(s.run_cycles, 88);
  // go2ball runs: p9 10, p7 5, p4 10 + 10, p3 30, p6 3 -> 6 runs, 68 cycles.
  EXPECT_EQ(s.go2ball_runs, 6);
  EXPECT_EQ(s.go2ball_run_cycles, 68);
  EXPECT_EQ(s.stuck_cycles, 10);
  EXPECT_EQ(s.stuck_chosen, 5);
  EXPECT_EQ(s.stuck_self, 10);
  EXPECT_EQ(s.assignment_cycles, 5);
  const auto teams = aggregate({g});
  const auto j = to_json(teams[0]);
  EXPECT_NEAR(j["go2ball"]["mean_run_s"].get<double>(), 8.8 / 7, 1e-9);
  EXPECT_NEAR(j["go2ball"]["stuck_chosen_share"].get<double>(), 5.0 / 90, 1e-12);
  // Exactly one on the ball per game (its mean and interval over games): 72 of 90 in both.
  const auto two = aggregate({g, g});
  EXPECT_EQ(two[0].one_handler_ci.n, 2u);
  EXPECT_NEAR(two[0].one_handler_ci.mean, 72.0 / 90, 1e-12);
  EXPECT_NEAR(to_json(two[0])["go2ball"]["one_handler_per_game"]["mean"].get<double>(), 72.0 / 90, 1e-12);
  std::printf(
      "[go2ball] 90 play_on cycles: handling 0/1/>1 = %ld/%ld/%ld, %ld runs mean %.3f s, stuck chosen %ld\n",
      s.handling[0], s.handling[1], s.handling[2], s.runs, 0.1 * s.run_cycles / s.runs, s.stuck_chosen);
}

TEST(PassMatchHand, EdgeCasesAndBreakdownWindow) {
  // L7 -> L9 at t=1, L9 -> L10 at t=5, L10 -> R4 (failed) at t=9; a breakdown 4..6 covers the 2nd.
  GameLog game = play_on_game(30);
  auto kick = [&](std::size_t frame, Unum unum, Side side = Side::Left) {
    game.frames[frame].players[static_cast<std::size_t>(slot_of(side, unum))].state |= 0x2;
    game.frames[frame].ball = {static_cast<double>(frame), 0, 1, 0};
  };
  kick(2, 7);
  kick(6, 9);
  kick(10, 10);
  kick(14, 4, Side::Right);
  game.breakdowns.push_back({4, 6});
  const auto events = extract_events(game, detect_touches(game, {false}));
  std::vector<Cycle> times;
  for (const auto& e : events)
    if (e.type == EventType::Pass) times.push_back(e.time1);
  ASSERT_EQ(times, (std::vector<Cycle>{1, 5, 9}));
  Plan plan;
  plan.set(7, 1, "pass2player", 9);  // expected by both 9 (t=2) and 11 (t=0): matched, several
  plan.set(9, 2, "receive_pass", 7);
  plan.set(11, 0, "receive_pass", 7);
  plan.set(9, 5, "pass2player", 10);  // in the breakdown: 10 expects L8's pass instead -> nobody
  plan.set(10, 5, "receive_pass", 8);
  plan.set(10, 9, "pass2player", 11);  // intercepted; 2 expected it (not 11): other_expected
  plan.set(2, 10, "receive_pass", 10);
  const fs::path dir = temp_dir("edges");
  plan.write(dir, "L", 0, 29);
  const GameResult g = analyse_game(game, events, read_all(dir));
  const PassMatchStats& p = g.teams[0].pass;
  EXPECT_EQ(p.passes, 3);
  EXPECT_EQ(p.completed, 2);
  EXPECT_EQ(p.failed, 1);
  EXPECT_EQ(p.planned, 3);
  EXPECT_EQ(p.matched, 1);
  EXPECT_EQ(p.several, 1);
  EXPECT_EQ(p.nobody, 1);
  EXPECT_EQ(p.other_expected, 1);
  EXPECT_EQ(p.planned_breakdown, 1);
  EXPECT_EQ(p.matched_breakdown, 0);
  EXPECT_EQ(p.chosen_received, 2);  // 7 chose 9 and 9 got it, 9 chose 10 and 10 got it
  ASSERT_EQ(g.checks.size(), 3u);
  EXPECT_EQ(g.checks[0].expecting, (std::vector<Unum>{9, 11}));
  EXPECT_TRUE(g.checks[1].in_breakdown);
  EXPECT_EQ(g.checks[2].outcome, PassOutcome::OtherExpected);
}

// ------------------------------------------------------------ files, bad input, the programs

TEST(PassstatsFiles, BreakdownsFromTheRcgAndBadLines) {
  // The HELIOS rcg with a comm_breakdown message, in a game folder with decision logs; one of them
  // has a bad line in the middle and a cut last line, one is foreign (not JSON at all).
  const fs::path run = temp_dir("run");
  const fs::path gdir = run / "001";
  fs::create_directories(gdir);
  {
    auto in = logio::LineReader::open(kHeliosRcg);
    ASSERT_TRUE(in);
    std::ofstream out(gdir / "helios.rcg");
    bool inserted = false;
    while (auto line = in->next()) {
      out << *line << "\n";
      if (!inserted && line->starts_with("(show ")) {
        out << "(msg 1 1 \"(comm_breakdown 100 2500)\")\n";
        inserted = true;
      }
    }
  }
  fs::copy_file(kHeliosRcl, gdir / "helios.rcl.gz");
  Plan plan;
  plan.write(gdir, "HELIOS_A", 0, 6000, "offer4pass");
  {
    std::ofstream f(gdir / "HELIOS_A-4.jsonl", std::ios::app);
    f << "{\"t\":6001,\"side\":\"l\",\"unum\":4,\"task\":\"gohome\"}\n{\"t\": 6002, \"side\": \"l\", \"unu";
  }
  {
    std::string text = slurp(gdir / "HELIOS_A-5.jsonl");
    text.insert(text.find('\n') + 1, "{\"t\":\"seven\",\"side\":\"l\",\"unum\":5}\n");
    std::ofstream(gdir / "HELIOS_A-5.jsonl") << text;
  }
  std::ofstream(gdir / "foreign-1.jsonl") << "this is not json\n";
  std::vector<std::string> notes;
  const auto files = find_games({run.string()}, notes);
  ASSERT_EQ(files.size(), 1u);
  EXPECT_EQ(files[0].decision_logs.size(), 12u);
  EXPECT_NE(files[0].rcl.find("helios.rcl.gz"), std::string::npos);
  auto g = analyse_files(files[0]);
  ASSERT_TRUE(g) << g.error().to_string();
  ASSERT_EQ(g->breakdowns.size(), 1u);
  EXPECT_EQ(g->breakdowns[0].start, 100);
  EXPECT_EQ(g->breakdowns[0].end, 2500);
  std::string all;
  for (const auto& w : g->warnings) all += w + "\n";
  std::printf("[files] warnings:\n%s", all.c_str());
  EXPECT_NE(all.find("HELIOS_A-5.jsonl:2: no integer field 't'"), std::string::npos) << all;
  EXPECT_NE(all.find("HELIOS_A-4.jsonl:6003: last line cut off"), std::string::npos) << all;
  EXPECT_NE(all.find("foreign-1.jsonl: no decision records (1 bad line(s))"), std::string::npos) << all;
  EXPECT_EQ(g->teams[0].logs, 11);
  // Every left pass is unplanned (offer4pass everywhere), 0 matched; the analysis still ran.
  EXPECT_EQ(g->teams[0].pass.unplanned, g->teams[0].pass.passes);
  EXPECT_GT(g->teams[0].go.cycles, 4500);

  // The program on the run folder plus a corrupt game folder: the good game is still reported.
  const fs::path bad = run / "002";
  fs::create_directories(bad);
  std::ofstream(bad / "x.rcg") << "ULG5\n(show garbage\n";
  const fs::path out = run / "out.json", err = run / "err.txt";
  const std::string cmd = std::string(UNISON_PASSSTATS_BIN) + " --json " + run.string() + " > " +
                          out.string() + " 2> " + err.string();
  const int rc = std::system(cmd.c_str());
  EXPECT_NE(rc, 0);
  const std::string errs = slurp(err);
  std::printf("[files] unison-passstats stderr:\n%s", errs.c_str());
  EXPECT_NE(errs.find("x.rcg"), std::string::npos);
  EXPECT_NE(errs.find("1 of 2 game(s) failed"), std::string::npos);
  const auto j = nlohmann::json::parse(slurp(out));
  ASSERT_EQ(j["games"].size(), 1u);
  EXPECT_EQ(j["teams"][0]["name"], "HELIOS_A");
  EXPECT_EQ(j["teams"][0]["goals_per_game"]["mean"], 2.0);
  EXPECT_EQ(j["games"][0]["breakdowns"][0][1], 2500);
}

TEST(DecisionLog, ParsesTheSchemaFields) {
  const std::string line =
      R"j({"t":12,"mode":"play_on","side":"r","unum":6,"strategy":"paper","comm":false,"version":19,)j"
      R"j("self":{"x":1.5,"y":-2,"vx":0.1,"vy":0,"body":-170,"neck":0,"stamina":8000,"effort":1,"sigma":0.1,"fix":0},)j"
      R"j("ball":{"x":3,"y":4,"vx":0.5,"vy":0,"age":2,"vel_age":3,"sigma":0.2},"players":[],"action":"intercept",)j"
      R"j("task":"receive_pass","partner":8,"target":[1,2],"receiver":null,"reach":{"me":3,"mate":null,"opp":5},)j"
      R"j("assignment":[{"unum":6,"task":"receive_pass","partner":8,"cost":3,"target":[1,2]},{"unum":8,"task":"pass2player","partner":6,"cost":null,"target":null}],)j"
      R"j("stuck":true,"dead":[2,11],"commands":"(dash 100)"})j";
  auto r = parse_decision_line(line);
  ASSERT_TRUE(r) << r.error().to_string();
  EXPECT_EQ(r->t, 12);
  EXPECT_EQ(r->side, Side::Right);
  EXPECT_EQ(r->unum, 6);
  EXPECT_EQ(r->task, Task::ReceivePass);
  EXPECT_EQ(r->partner, 8);
  EXPECT_EQ(r->stuck, true);
  EXPECT_EQ(r->comm, false);
  EXPECT_EQ(r->version, 19);
  ASSERT_TRUE(r->assignment);
  ASSERT_EQ(r->assignment->size(), 2u);
  EXPECT_EQ((*r->assignment)[1].task, Task::Pass2Player);
  EXPECT_EQ(r->dead, (std::vector<int>{2, 11}));
  ASSERT_TRUE(r->self && r->ball);
  EXPECT_EQ(r->self->body, -170);
  EXPECT_EQ(r->ball->age, 2);
  EXPECT_EQ(parse_decision_line(R"({"t":1,"side":"l","unum":1,"task":"set_play"})")->task, Task::SetPlay);
  EXPECT_EQ(parse_decision_line(R"({"t":1,"side":"l","unum":1,"task":"juggle"})")->task, std::nullopt);
  EXPECT_FALSE(parse_decision_line(R"({"t":1,"side":"x","unum":1})"));
  EXPECT_FALSE(parse_decision_line(R"({"t":1,"side":"l","unum":12})"));
  EXPECT_EQ(parse_decision_line(R"({"t":1,"side":"l","unum":1,"stuck":"yes"})").error().message,
            "field 'stuck' is not a boolean");
  EXPECT_TRUE(parse_decision_line(R"({"t":1,"side":"l","unum":1})"));  // an older player's minimal record
}

TEST(WmError, AgainstTheRcgGroundTruth) {
  auto game = load_game(kHeliosRcg);
  ASSERT_TRUE(game);
  // Player l5 believes itself 0.3 m right of where it is and 10 deg off; sees the ball 1 m off
  // on even cycles (age 0), and has an old ball (age 5, not counted) on odd ones.
  const fs::path dir = temp_dir("wm");
  {
    std::ofstream f(dir / "HELIOS_A-5.jsonl");
    f << std::setprecision(10);
    for (const auto& fr : game->frames) {
      if (fr.mode != PlayMode::PlayOn) continue;
      const auto& p = fr.players[static_cast<std::size_t>(slot_of(Side::Left, 5))];
      const bool even = fr.time % 2 == 0;
      f << "{\"t\":" << fr.time
        << ",\"mode\":\"play_on\",\"side\":\"l\",\"unum\":5,\"version\":19,\"self\":{\"x\":" << p.x + 0.3
        << ",\"y\":" << p.y << ",\"vx\":0,\"vy\":0,\"body\":" << p.body + (p.body > 175 ? -350 : 10)
        << "},\"ball\":{\"x\":" << fr.ball.x << ",\"y\":" << fr.ball.y + 1.0 << ",\"vx\":" << fr.ball.vx
        << ",\"vy\":" << fr.ball.vy << ",\"age\":" << (even ? 0 : 5) << "}}\n";
    }
  }
  const auto logs = read_all(dir);
  const auto wm = world_model_error(*game, logs);
  ASSERT_EQ(wm.size(), 1u);
  EXPECT_EQ(wm[0].team, "HELIOS_A");
  EXPECT_EQ(wm[0].version, "19");
  EXPECT_GT(wm[0].records, 4500u);
  EXPECT_NEAR(wm[0].self_pos.mean, 0.3, 1e-4);  // floats in the rcg: 1e-4
  EXPECT_NEAR(wm[0].self_pos.p95, 0.3, 1e-4);
  EXPECT_NEAR(wm[0].body.mean, 10.0, 1e-3);
  EXPECT_NEAR(wm[0].ball_pos.mean, 1.0, 1e-6);
  EXPECT_NEAR(wm[0].ball_vel.max, 0.0, 1e-9);
  EXPECT_NEAR(static_cast<double>(wm[0].ball_pos.n) / static_cast<double>(wm[0].records), 0.5, 0.02);
  std::printf("[wm] %zu records, self %.4f m, body %.4f deg, ball %.4f m over %zu\n", wm[0].records,
              wm[0].self_pos.mean, wm[0].body.mean, wm[0].ball_pos.mean, wm[0].ball_pos.n);
}

// ------------------------------------------------------------ statistics of runs

TEST(Summary, MeanCiWilsonAndTQuantiles) {
  EXPECT_NEAR(t_quantile_975(1), 12.706205, 1e-6);
  EXPECT_NEAR(t_quantile_975(9), 2.262157, 1e-6);
  EXPECT_NEAR(t_quantile_975(45), 2.014103, 2e-4);
  EXPECT_NEAR(t_quantile_975(100000), 1.959964, 1e-4);
  const MeanCI m = mean_ci({1, 2, 3, 4, 5});
  EXPECT_DOUBLE_EQ(m.mean, 3.0);
  EXPECT_NEAR(m.sd, std::sqrt(2.5), 1e-12);
  EXPECT_NEAR(m.half, 2.776445 * std::sqrt(2.5) / std::sqrt(5.0), 1e-6);
  EXPECT_EQ(mean_ci({7}).half, 0.0);
  EXPECT_EQ(mean_ci({}).n, 0u);
  const Share s = wilson(5, 10);
  EXPECT_NEAR(s.lo, 0.236593, 1e-5);
  EXPECT_NEAR(s.hi, 0.763407, 1e-5);
  EXPECT_NEAR(wilson(0, 20).hi, 0.161125, 1e-5);
  EXPECT_EQ(wilson(0, 20).lo, 0.0);
}

TEST(Summary, RunTableAndTheProgram) {
  const fs::path run = temp_dir("runsum");
  const std::vector<std::tuple<int, int, bool>> scores{
      {3, 1, true}, {0, 0, true}, {1, 2, true}, {4, 0, true}, {0, 0, false}};
  for (std::size_t i = 0; i < scores.size(); ++i) {
    const auto [l, r, ok] = scores[i];
    const fs::path d = run / fmt_dir(i);
    fs::create_directories(d);
    nlohmann::json j{{"dir", d.string()}, {"ok", ok}, {"seed", 10 + i}, {"wall_s", 60.0}};
    if (ok)
      j.update({{"teams", {"Unison", "Solo"}}, {"score", {l, r}}, {"cycles", 6000}});
    else
      j["error"] = "unison-server failed";
    std::ofstream(d / "summary.json") << j.dump();
  }
  std::ofstream(run / "summary.json") << R"({"games": [], "played": 0})";  // the run's own: skipped
  std::vector<GameSummary> games;
  for (std::size_t i = 0; i < scores.size(); ++i) {
    auto g = read_game_summary((run / fmt_dir(i) / "summary.json").string());
    ASSERT_TRUE(g) << g.error().to_string();
    games.push_back(*g);
  }
  const RunSummary s = summarize_run(games);
  EXPECT_EQ(s.played, 4);
  EXPECT_EQ(s.failed, 1);
  EXPECT_EQ(s.wins, 2);
  EXPECT_EQ(s.draws, 1);
  EXPECT_EQ(s.losses, 1);
  EXPECT_DOUBLE_EQ(s.goals_l.mean, 2.0);
  EXPECT_DOUBLE_EQ(s.goals_r.mean, 0.75);
  EXPECT_NEAR(s.goals_l.half, 3.182446 * std::sqrt(10.0 / 3.0) / 2.0, 1e-6);
  EXPECT_EQ(s.cycles, 24000);
  EXPECT_EQ(s.left, "Unison");
  const std::string out = (run / "out.txt").string(), js = (run / "run.json").string();
  const int rc = std::system(
      (std::string(UNISON_RUNSUMMARY_BIN) + " " + run.string() + " --write " + js + " > " + out).c_str());
  EXPECT_EQ(rc, 0);
  const std::string text = slurp(out);
  std::printf("[runsummary]\n%s", text.c_str());
  EXPECT_NE(text.find("W/D/L (left): 2/1/1"), std::string::npos);
  EXPECT_NE(text.find("mean goals: Unison 2.00 +- 2.91 : 0.75 +- 1.52 Solo"), std::string::npos);
  EXPECT_NE(text.find("FAILED: unison-server failed"), std::string::npos);
  const auto j = nlohmann::json::parse(slurp(js));
  EXPECT_EQ(j["played"], 4);
  EXPECT_EQ(j["games"].size(), 5u);
  // A broken summary.json is an error naming the file; the others still count.
  std::ofstream(run / "003" / "summary.json") << "{\"teams\": [\"a\"";
  const int rc2 =
      std::system((std::string(UNISON_RUNSUMMARY_BIN) + " " + run.string() + " > " + out + " 2>&1").c_str());
  EXPECT_NE(rc2, 0);
  EXPECT_NE(slurp(out).find("003/summary.json"), std::string::npos);
}
