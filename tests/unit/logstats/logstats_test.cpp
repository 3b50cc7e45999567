// unison::logstats on the real-server logs of fixtures/, checked against reference counts that this
// test makes itself from the raw text (its own line scanning of the rcg and rcl, not core/logio's
// parsers nor the library's detection), and on a hand-built game whose events are known.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <tuple>
#include <vector>

#include <nlohmann/json.hpp>

#include "unison/logio/text_file.hpp"
#include "unison/logstats/events.hpp"
#include "unison/logstats/game.hpp"
#include "unison/logstats/stats.hpp"
#include "unison/logstats/svg.hpp"

using namespace unison;
using namespace unison::logstats;

namespace {

const std::string kFixtures = UNISON_FIXTURES_DIR;
const std::string kHeliosRcg =
    kFixtures + "/rcssserver-19/logs/20261213053638-HELIOS_A_2-vs-HELIOS_B_2.rcg.gz";
const std::string kHeliosRcl =
    kFixtures + "/rcssserver-19/logs/20261213053638-HELIOS_A_2-vs-HELIOS_B_2.rcl.gz";
const std::string kCyrusRcg = kFixtures + "/competition/20190314135110-CYRUS_0-vs-HELIOS2018_1.rcg.gz";

// ------------------------------------------------------------ the reference: raw text scanning

struct RawPlayer {
  unsigned state = 0;
  double x = 0, y = 0;
};
struct RawShow {
  int time = 0, stime = 0;
  bool play_on = false;
  std::string mode;
  double bx = 0, by = 0, bvx = 0, bvy = 0;
  std::map<std::pair<char, int>, RawPlayer> players;
};
struct RawCommand {
  int time = 0, stime = 0;
  char side = 0;
  int unum = 0;
  std::string message;
};
struct Raw {
  std::vector<RawShow> shows;
  std::vector<RawCommand> commands;
  std::string left, right;
  int score_l = 0, score_r = 0;
};

std::vector<std::string> read_lines(const std::string& path) {
  auto r = logio::LineReader::open(path);
  EXPECT_TRUE(r) << path;
  std::vector<std::string> out;
  if (!r) return out;
  while (auto l = r->next()) out.emplace_back(*l);
  return out;
}

Raw scan(const std::string& rcg, const std::string& rcl) {
  Raw raw;
  std::string mode;
  for (const auto& line : read_lines(rcg)) {
    if (line.rfind("(playmode ", 0) == 0) {
      char name[64] = {};
      int t = 0;
      if (std::sscanf(line.c_str(), "(playmode %d %63[^)])", &t, name) == 2) mode = name;
    } else if (line.rfind("(team ", 0) == 0) {
      char l[64] = {}, r[64] = {};
      int t = 0;
      std::sscanf(line.c_str(), "(team %d %63s %63s %d %d", &t, l, r, &raw.score_l, &raw.score_r);
      raw.left = l;
      raw.right = r;
    } else if (line.rfind("(show ", 0) == 0) {
      RawShow s;
      s.time = std::atoi(line.c_str() + 6);
      if (!raw.shows.empty() && raw.shows.back().time == s.time) s.stime = raw.shows.back().stime + 1;
      s.mode = mode;
      s.play_on = mode == "play_on";
      const auto b = line.find("((b) ");
      std::sscanf(line.c_str() + b, "((b) %lf %lf %lf %lf", &s.bx, &s.by, &s.bvx, &s.bvy);
      for (std::size_t p = line.find("((", b + 1); p != std::string::npos; p = line.find("((", p + 1)) {
        char side = 0;
        int unum = 0, type = 0;
        RawPlayer pl;
        if (std::sscanf(line.c_str() + p, "((%c %d) %d %x %lf %lf", &side, &unum, &type, &pl.state, &pl.x,
                        &pl.y) == 6)
          s.players[{side, unum}] = pl;
      }
      raw.shows.push_back(std::move(s));
    }
  }
  if (rcl.empty()) return raw;
  for (const auto& line : read_lines(rcl)) {
    const auto tab = line.find('\t');
    const auto recv = line.find("Recv ", tab);
    if (tab == std::string::npos || recv != tab + 1) continue;
    const auto colon = line.find(": ", recv);
    const std::string who = line.substr(recv + 5, colon - recv - 5);
    const auto us = who.rfind('_');
    const std::string team = who.substr(0, us), num = who.substr(us + 1);
    if (num.empty() || num.find_first_not_of("0123456789") != std::string::npos) continue;  // a coach
    RawCommand c;
    std::sscanf(line.c_str(), "%d,%d", &c.time, &c.stime);
    c.side = team == raw.left ? 'l' : 'r';
    c.unum = std::stoi(num);
    c.message = line.substr(colon + 2);
    raw.commands.push_back(std::move(c));
  }
  return raw;
}

/// Index of the show answering a command at (t, st): the first show later than (t, st).
std::size_t next_show(const Raw& raw, int t, int st) {
  std::size_t i = 0;
  while (i < raw.shows.size() && std::pair{raw.shows[i].time, raw.shows[i].stime} <= std::pair{t, st}) ++i;
  return i;
}

struct RefTouch {
  std::size_t show;
  char side;
  int unum;
};

/// Reference kicks from the rcl: a "(kick " command whose answering show carries the player's kick
/// bit 0x2 without the fault bit 0x4 (loganalyzer3's rule). Also counts the commands left
/// unconfirmed (not executed or faulted).
std::vector<RefTouch> reference_kicks(const Raw& raw, int* unconfirmed) {
  std::vector<RefTouch> out;
  *unconfirmed = 0;
  std::size_t cursor = 0;  // commands are in time order: walk the shows along
  for (const auto& c : raw.commands) {
    if (c.message.find("(kick ") == std::string::npos) continue;
    while (cursor < raw.shows.size() &&
           std::pair{raw.shows[cursor].time, raw.shows[cursor].stime} <= std::pair{c.time, c.stime})
      ++cursor;
    EXPECT_EQ(cursor, next_show(raw, c.time, c.stime));
    if (cursor >= raw.shows.size()) continue;
    const auto it = raw.shows[cursor].players.find({c.side, c.unum});
    if (it == raw.shows[cursor].players.end() || !(it->second.state & 0x2) || (it->second.state & 0x4)) {
      ++*unconfirmed;
      continue;
    }
    if (!out.empty() && out.back().show == cursor && out.back().side == c.side && out.back().unum == c.unum)
      continue;
    out.push_back({cursor, c.side, c.unum});
  }
  return out;
}

/// Reference kicks from the state bits alone: every show where a player has 0x2 and not 0x4.
std::vector<RefTouch> reference_kick_bits(const Raw& raw) {
  std::vector<RefTouch> out;
  for (std::size_t i = 1; i < raw.shows.size(); ++i)
    for (const auto& [id, p] : raw.shows[i].players)
      if ((p.state & 0x2) && !(p.state & 0x4)) out.push_back({i, id.first, id.second});
  return out;
}

/// Reference successful tackles / catches: the first show with the bit, without the fault bit.
std::vector<RefTouch> reference_first_bits(const Raw& raw, unsigned bit, unsigned fault) {
  std::vector<RefTouch> out;
  for (std::size_t i = 1; i < raw.shows.size(); ++i)
    for (const auto& [id, p] : raw.shows[i].players) {
      const auto prev = raw.shows[i - 1].players.find(id);
      const unsigned before = prev == raw.shows[i - 1].players.end() ? 0 : prev->second.state;
      if ((p.state & bit) && !(p.state & fault) && !(before & (bit | fault)))
        out.push_back({i, id.first, id.second});
    }
  return out;
}

struct RefFigures {
  int passes_l = 0, passes_r = 0;          ///< successful passes (the library's definition)
  int la3_passes_l = 0, la3_passes_r = 0;  ///< loganalyzer3's countPass rule (kicks only)
  int poss_l = 0, poss_r = 0, play_on = 0;
  int kicks_l = 0, kicks_r = 0;
};

/// The figures, recomputed from the reference touches:
///  - possession: the side of the last touch, neutral when both sides touched in one step, reset
///    to neutral at every play-mode change, counted over the play_on shows;
///  - passes: consecutive touches A, B by different players of one side with every show from A's to
///    the one before B in play_on, A not a shot (the shot test is the library's is_shot, itself
///    checked on hand cases below); and loganalyzer3's rule: consecutive kicks by one side,
///    different players, no play-mode change between them.
RefFigures reference_figures(const Raw& raw, std::vector<RefTouch> touches,
                             const std::vector<RefTouch>& kicks) {
  // Touches of one step in player order (l1..l11, r1..r11), as the library orders them.
  std::sort(touches.begin(), touches.end(), [](const RefTouch& a, const RefTouch& b) {
    return std::tuple(a.show, a.side, a.unum) < std::tuple(b.show, b.side, b.unum);
  });
  RefFigures f;
  for (const auto& k : kicks) (k.side == 'l' ? f.kicks_l : f.kicks_r)++;
  // Possession.
  char dom = 'n';
  std::size_t ti = 0;
  for (std::size_t i = 0; i < raw.shows.size(); ++i) {
    if (i > 0 && raw.shows[i].mode != raw.shows[i - 1].mode) dom = 'n';
    bool l = false, r = false;
    for (; ti < touches.size() && touches[ti].show == i; ++ti) (touches[ti].side == 'l' ? l : r) = true;
    if (l && r)
      dom = 'n';
    else if (l)
      dom = 'l';
    else if (r)
      dom = 'r';
    if (!raw.shows[i].play_on) continue;
    ++f.play_on;
    if (dom == 'l') ++f.poss_l;
    if (dom == 'r') ++f.poss_r;
  }
  // Passes, the library's definition; a show touched by both sides is contested (no pass to or from it).
  std::map<std::size_t, std::set<char>> sides;
  for (const auto& t : touches) sides[t.show].insert(t.side);
  for (std::size_t i = 0; i + 1 < touches.size(); ++i) {
    const auto& a = touches[i];
    const auto& b = touches[i + 1];
    if (a.side != b.side || a.unum == b.unum || a.show == b.show) continue;
    if (sides[a.show].size() == 2 || sides[b.show].size() == 2) continue;
    bool stopped = false;
    // A set piece's mode may last after its kick (a goal kick until the ball leaves the area).
    const std::string& set_piece = raw.shows[a.show - 1].mode;
    std::size_t from = a.show;
    while (set_piece != "play_on" && from < b.show && raw.shows[from].mode == set_piece) ++from;
    for (std::size_t s = from; s < b.show; ++s) stopped = stopped || !raw.shows[s].play_on;
    if (stopped) continue;
    const auto& before = raw.shows[a.show - 1];
    const auto& after = raw.shows[a.show];
    if (is_shot(a.side == 'l' ? Side::Left : Side::Right, before.bx, before.by, after.bvx, after.bvy))
      continue;
    (a.side == 'l' ? f.passes_l : f.passes_r)++;
  }
  // loganalyzer3.
  for (std::size_t i = 0; i + 1 < kicks.size(); ++i) {
    const auto& a = kicks[i];
    const auto& b = kicks[i + 1];
    bool changed = false;
    for (std::size_t s = a.show; s < b.show; ++s)
      changed = changed || raw.shows[s + 1].mode != raw.shows[s].mode;
    if (!changed && a.side == b.side && a.unum != b.unum) (a.side == 'l' ? f.la3_passes_l : f.la3_passes_r)++;
  }
  return f;
}

/// Reference shots from the ball's real path, not from its velocity: a touch after which the ball,
/// in the following shows (until the next touch, at most 40 shows), comes within 2 m of the
/// attacked goal line between the posts widened by 1.5 m, or a goal for the toucher's side follows.
std::pair<int, int> reference_shots(const Raw& raw, std::vector<RefTouch> touches) {
  std::sort(touches.begin(), touches.end(), [](const RefTouch& a, const RefTouch& b) {
    return std::tuple(a.show, a.side, a.unum) < std::tuple(b.show, b.side, b.unum);
  });
  int l = 0, r = 0;
  for (std::size_t i = 0; i < touches.size(); ++i) {
    const auto& a = touches[i];
    const std::size_t next = i + 1 < touches.size() ? touches[i + 1].show : raw.shows.size();
    if (next == a.show) continue;
    const double gx = a.side == 'l' ? 52.5 : -52.5;
    const std::string goal = std::string("goal_") + a.side;
    bool hit = false;
    for (std::size_t s = a.show; s < next && s < a.show + 40 && !hit; ++s) {
      const auto& sh = raw.shows[s];
      if (sh.mode == goal)
        hit = true;
      else if (s > a.show && sh.mode != raw.shows[s - 1].mode)
        break;
      else
        hit = std::abs(sh.bx - gx) < 2.0 && std::abs(sh.by) <= 7.01 + 1.5;
    }
    if (hit) (a.side == 'l' ? l : r)++;
  }
  return {l, r};
}

struct Analysed {
  GameLog game;
  std::vector<Touch> touches;
  std::vector<Event> events;
  MatchStats stats;
};

Analysed analyse(const std::string& rcg, const std::string& rcl, bool use_rcl = true) {
  auto g = load_game(rcg, rcl);
  EXPECT_TRUE(g) << (g ? "" : g.error().to_string());
  Analysed a{std::move(*g), {}, {}, {}};
  a.touches = detect_touches(a.game, {use_rcl});
  a.events = extract_events(a.game, a.touches);
  a.stats = compute_stats(a.game, a.touches, a.events);
  return a;
}

int count_touches(const std::vector<Touch>& t, TouchKind kind, Side side) {
  int n = 0;
  for (const auto& x : t) n += x.kind == kind && x.success && x.player.side == side;
  return n;
}

void print_figures(const char* what, const MatchStats& s) {
  for (Side side : {Side::Left, Side::Right}) {
    const auto& t = s.team(side);
    std::printf(
        "[%s] %-10s goals %d  possession %.1f%%  kicks %d  passes %d ok / %d failed (f/b/l/r %d/%d/%d/%d)  "
        "shots %d (%d scored)  tackles %d/%d  dribbles %d  interceptions %d  area entries %d\n",
        what, t.name.c_str(), t.goals, s.possession(side), t.kicks, t.passes_ok, t.passes_failed,
        t.passes_by_direction[0], t.passes_by_direction[1], t.passes_by_direction[2],
        t.passes_by_direction[3], t.shots, t.shots_scored, t.tackles_ok, t.tackles, t.dribbles,
        t.interceptions, t.penalty_area_entries);
  }
}

std::string temp_path(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / "unison_logstats_test";
  std::filesystem::create_directories(dir);
  return (dir / name).string();
}

}  // namespace

// ------------------------------------------------------------ the real logs

TEST(LogstatsHelios, TeamsScoreAndAgainstReferenceCounts) {
  const Analysed a = analyse(kHeliosRcg, kHeliosRcl);
  const MatchStats& s = a.stats;
  EXPECT_EQ(s.teams[0].name, "HELIOS_A");
  EXPECT_EQ(s.teams[1].name, "HELIOS_B");
  EXPECT_EQ(s.teams[0].goals, 2);
  EXPECT_EQ(s.teams[1].goals, 2);
  EXPECT_EQ(s.version, 6);
  EXPECT_TRUE(s.finished);
  EXPECT_EQ(s.last_time, 6000);
  print_figures("HELIOS rcl", s);

  const Raw raw = scan(kHeliosRcg, kHeliosRcl);
  ASSERT_EQ(raw.shows.size(), a.game.frames.size());
  int unconfirmed = 0;
  const auto kicks = reference_kicks(raw, &unconfirmed);
  int kick_commands = 0;
  for (const auto& c : raw.commands) kick_commands += c.message.find("(kick ") != std::string::npos;
  std::printf(
      "[HELIOS] rcl kick commands %d, confirmed by the next show's kick bit %zu, not executed/faulted %d\n",
      kick_commands, kicks.size(), unconfirmed);
  // Every kick the rcl shows must be confirmed by a show, and every show's kick bit must have a
  // command behind it: both sources tell the same story on the real server.
  const auto bits = reference_kick_bits(raw);
  EXPECT_EQ(kicks.size(), bits.size());
  auto tackles = reference_first_bits(raw, 0x1000, 0x2000);
  auto catches = reference_first_bits(raw, 0x10, 0x20);
  std::vector<RefTouch> all = kicks;
  all.insert(all.end(), tackles.begin(), tackles.end());
  all.insert(all.end(), catches.begin(), catches.end());
  const RefFigures ref = reference_figures(raw, all, kicks);

  EXPECT_EQ(count_touches(a.touches, TouchKind::Kick, Side::Left), ref.kicks_l);
  EXPECT_EQ(count_touches(a.touches, TouchKind::Kick, Side::Right), ref.kicks_r);
  EXPECT_EQ(s.teams[0].kicks, ref.kicks_l);
  EXPECT_EQ(s.teams[1].kicks, ref.kicks_r);
  int ref_tackles_l = 0, ref_tackles_r = 0;
  for (const auto& t : tackles) (t.side == 'l' ? ref_tackles_l : ref_tackles_r)++;
  EXPECT_EQ(s.teams[0].tackles_ok, ref_tackles_l);
  EXPECT_EQ(s.teams[1].tackles_ok, ref_tackles_r);
  EXPECT_EQ(s.play_on_cycles, ref.play_on);
  EXPECT_EQ(s.teams[0].possession_cycles, ref.poss_l);
  EXPECT_EQ(s.teams[1].possession_cycles, ref.poss_r);
  EXPECT_EQ(s.teams[0].passes_ok, ref.passes_l);
  EXPECT_EQ(s.teams[1].passes_ok, ref.passes_r);
  std::printf(
      "[HELIOS] reference: kicks %d/%d, tackles %d/%d, possession %d/%d of %d play_on shows, "
      "passes %d/%d; loganalyzer3 countPass rule %d/%d\n",
      ref.kicks_l, ref.kicks_r, ref_tackles_l, ref_tackles_r, ref.poss_l, ref.poss_r, ref.play_on,
      ref.passes_l, ref.passes_r, ref.la3_passes_l, ref.la3_passes_r);
  // loganalyzer3's rule counts kicks only and no shots; it must land near the library's figure.
  EXPECT_NEAR(s.teams[0].passes_ok, ref.la3_passes_l, 0.15 * ref.la3_passes_l + 3);
  EXPECT_NEAR(s.teams[1].passes_ok, ref.la3_passes_r, 0.15 * ref.la3_passes_r + 3);

  const auto [ref_shots_l, ref_shots_r] = reference_shots(raw, all);
  std::printf("[HELIOS] shots %d/%d, reference from the ball's path %d/%d\n", s.teams[0].shots,
              s.teams[1].shots, ref_shots_l, ref_shots_r);
  EXPECT_NEAR(s.teams[0].shots, ref_shots_l, 2);
  EXPECT_NEAR(s.teams[1].shots, ref_shots_r, 2);
  // Shots: every goal ends a Shoot event with success (no own goals in this match).
  EXPECT_EQ(s.teams[0].shots_scored, 2);
  EXPECT_EQ(s.teams[1].shots_scored, 2);
  EXPECT_GE(s.teams[0].shots, 2);
  EXPECT_GE(s.teams[1].shots, 2);
  // The play modes of the match (the rcl's referee calls: see the fixture).
  EXPECT_EQ(s.teams[0].kick_offs + s.teams[1].kick_offs, 6);  // 2 halves + 4 goals
  EXPECT_EQ(s.teams[0].corner_kicks, 1);
  EXPECT_EQ(s.teams[1].corner_kicks, 2);
  EXPECT_EQ(s.teams[0].yellow_cards, 1);
  EXPECT_EQ(s.teams[1].yellow_cards, 1);
  EXPECT_EQ(s.teams[0].offsides + s.teams[1].offsides, 0);
  EXPECT_TRUE(s.teams[0].disconnected.empty());
  EXPECT_TRUE(s.teams[1].disconnected.empty());
  EXPECT_NEAR(
      s.possession(Side::Left) + s.possession(Side::Right) + 100.0 * s.neutral_cycles / s.play_on_cycles,
      100.0, 1e-9);
}

TEST(LogstatsHelios, StateBitsAloneGiveTheSameTouches) {
  const Analysed with = analyse(kHeliosRcg, kHeliosRcl, true);
  const Analysed without = analyse(kHeliosRcg, {}, false);
  print_figures("HELIOS bits", without.stats);
  auto key = [](const Touch& t) {
    return std::tuple(t.frame, t.player, static_cast<int>(t.kind), t.success);
  };
  std::vector<std::tuple<std::size_t, PlayerId, int, bool>> a, b;
  for (const auto& t : with.touches) a.push_back(key(t));
  for (const auto& t : without.touches) b.push_back(key(t));
  std::sort(a.begin(), a.end());
  std::sort(b.begin(), b.end());
  EXPECT_EQ(a, b);
  EXPECT_EQ(with.stats.teams[0].possession_cycles, without.stats.teams[0].possession_cycles);
}

TEST(LogstatsCompetition, PartialV5LogWithoutRcl) {
  const Analysed a = analyse(kCyrusRcg, {});
  const MatchStats& s = a.stats;
  EXPECT_EQ(s.teams[0].name, "CYRUS");
  EXPECT_EQ(s.teams[1].name, "HELIOS2018");
  EXPECT_EQ(s.teams[0].goals, 0);
  EXPECT_EQ(s.teams[1].goals, 1);
  EXPECT_EQ(s.version, 5);
  EXPECT_FALSE(s.finished);
  EXPECT_EQ(s.last_time, 485);
  EXPECT_NE(s.result.find("CYRUS_0-vs-HELIOS2018_1"), std::string::npos);
  print_figures("CYRUS", s);

  const Raw raw = scan(kCyrusRcg, {});
  ASSERT_EQ(raw.shows.size(), a.game.frames.size());
  const auto kicks = reference_kick_bits(raw);
  auto all = kicks;
  for (auto v : {reference_first_bits(raw, 0x1000, 0x2000), reference_first_bits(raw, 0x10, 0x20)})
    all.insert(all.end(), v.begin(), v.end());
  const RefFigures ref = reference_figures(raw, all, kicks);
  std::printf(
      "[CYRUS] reference: kicks %d/%d, possession %d/%d of %d play_on shows, passes %d/%d; "
      "loganalyzer3 rule %d/%d\n",
      ref.kicks_l, ref.kicks_r, ref.poss_l, ref.poss_r, ref.play_on, ref.passes_l, ref.passes_r,
      ref.la3_passes_l, ref.la3_passes_r);
  EXPECT_EQ(s.teams[0].kicks, ref.kicks_l);
  EXPECT_EQ(s.teams[1].kicks, ref.kicks_r);
  EXPECT_EQ(s.play_on_cycles, ref.play_on);
  EXPECT_EQ(s.teams[0].possession_cycles, ref.poss_l);
  EXPECT_EQ(s.teams[1].possession_cycles, ref.poss_r);
  EXPECT_EQ(s.teams[0].passes_ok, ref.passes_l);
  EXPECT_EQ(s.teams[1].passes_ok, ref.passes_r);
  EXPECT_EQ(s.teams[1].shots_scored, 1);
  const auto [ref_shots_l, ref_shots_r] = reference_shots(raw, all);
  std::printf("[CYRUS] shots %d/%d, reference from the ball's path %d/%d\n", s.teams[0].shots,
              s.teams[1].shots, ref_shots_l, ref_shots_r);
  EXPECT_NEAR(s.teams[0].shots, ref_shots_l, 1);
  EXPECT_NEAR(s.teams[1].shots, ref_shots_r, 1);
  // CYRUS players 10, 9 and 11 leave the field (state 0) in this recording.
  ASSERT_EQ(s.teams[0].disconnected.size(), 3u);
  EXPECT_EQ(s.teams[0].disconnected[0], (std::pair<Unum, Cycle>{10, 93}));
  EXPECT_TRUE(s.teams[1].disconnected.empty());
}

// ------------------------------------------------------------ outputs

TEST(LogstatsOutput, CsvJsonSvg) {
  const Analysed a = analyse(kHeliosRcg, kHeliosRcl);
  std::ostringstream csv;
  write_events_csv(csv, a.events);
  std::istringstream in(csv.str());
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, "Type,Side1,Unum1,Time1,Mode1,X1,Y1,Side2,Unum2,Time2,X2,Y2,Success");
  int rows = 0, passes = 0, ok_passes = 0;
  while (std::getline(in, line)) {
    ++rows;
    EXPECT_EQ(std::count(line.begin(), line.end(), ','), 12) << line;
    if (line.rfind("Pass,", 0) == 0) {
      ++passes;
      ok_passes += line.ends_with(",true");
    }
  }
  EXPECT_EQ(rows, static_cast<int>(a.events.size()));
  EXPECT_EQ(passes, a.stats.teams[0].passes + a.stats.teams[1].passes);
  EXPECT_EQ(ok_passes, a.stats.teams[0].passes_ok + a.stats.teams[1].passes_ok);
  std::printf("[CSV] %d events, %d passes (%d ok)\n", rows, passes, ok_passes);

  const auto j = nlohmann::json::parse(to_json(a.stats).dump());
  EXPECT_EQ(j["teams"][0]["name"], "HELIOS_A");
  EXPECT_EQ(j["score"][0], 2);
  EXPECT_EQ(j["teams"][1]["passes"]["successful"], a.stats.teams[1].passes_ok);
  const auto one = to_json(a.stats, {Side::Right});
  ASSERT_EQ(one["teams"].size(), 1u);
  EXPECT_EQ(one["teams"][0]["name"], "HELIOS_B");

  std::ostringstream svg;
  write_svg(svg, a.game, a.events);
  const std::string t = svg.str();
  EXPECT_EQ(t.rfind("<?xml", 0), 0u);
  EXPECT_TRUE(t.ends_with("</svg>\n"));
  std::size_t arrows = 0;
  for (auto p = t.find("<title>"); p != std::string::npos; p = t.find("<title>", p + 1)) ++arrows;
  EXPECT_EQ(static_cast<int>(arrows), a.stats.teams[0].passes + a.stats.teams[1].passes +
                                          a.stats.teams[0].shots + a.stats.teams[1].shots);
  EXPECT_NE(t.find("<polyline"), std::string::npos);
  std::ofstream(temp_path("helios.svg")) << t;
  std::printf("[SVG] %zu bytes, %zu arrows, written to %s\n", t.size(), arrows,
              temp_path("helios.svg").c_str());
}

// ------------------------------------------------------------ bad input

TEST(LogstatsBadInput, TruncatedCorruptForeignNameFileAndLine) {
  // Truncated gzip: the first 100 kB of the real log.
  const std::string cut = temp_path("cut.rcg.gz");
  {
    std::ifstream src(kHeliosRcg, std::ios::binary);
    std::string bytes(100000, '\0');
    src.read(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    std::ofstream(cut, std::ios::binary) << bytes;
  }
  auto g = load_game(cut);
  ASSERT_FALSE(g);
  EXPECT_NE(g.error().to_string().find(cut + ":"), std::string::npos) << g.error().to_string();
  std::printf("[bad] %s\n", g.error().to_string().c_str());

  // A corrupt show at line 40 of a plain copy.
  const std::string bad = temp_path("corrupt.rcg");
  {
    auto lines = read_lines(kCyrusRcg);
    std::ofstream o(bad);
    for (std::size_t i = 0; i < 200 && i < lines.size(); ++i)
      o << (i == 39 ? "(show 7 ((b) 1 2 x" : lines[i]) << "\n";
  }
  g = load_game(bad);
  ASSERT_FALSE(g);
  EXPECT_NE(g.error().to_string().find(bad + ":40"), std::string::npos) << g.error().to_string();
  std::printf("[bad] %s\n", g.error().to_string().c_str());
  auto lenient = load_game(bad, {}, {true});
  ASSERT_TRUE(lenient);
  EXPECT_EQ(lenient->warnings.size(), 1u);

  // A foreign file.
  const std::string foreign = kFixtures + "/README.md";
  g = load_game(foreign);
  ASSERT_FALSE(g);
  EXPECT_NE(g.error().to_string().find(foreign + ":1"), std::string::npos) << g.error().to_string();
  EXPECT_NE(g.error().to_string().find("not an rcg"), std::string::npos);
  std::printf("[bad] %s\n", g.error().to_string().c_str());

  // An rcl of another match.
  const std::string other_rcl = temp_path("other.rcl");
  std::ofstream(other_rcl) << "0,1\tRecv FOO_1: (init FOO (version 18))\n";
  g = load_game(kCyrusRcg, other_rcl);
  ASSERT_FALSE(g);
  EXPECT_NE(g.error().to_string().find(other_rcl + ":1"), std::string::npos) << g.error().to_string();
  // A refused client among the real ones is only a warning.
  const std::string mixed_rcl = temp_path("mixed.rcl");
  std::ofstream(mixed_rcl) << "0,1\tRecv CYRUS_1: (turn 0)\n0,2\tRecv FOO_1: (init FOO (version 18))\n";
  g = load_game(kCyrusRcg, mixed_rcl);
  ASSERT_TRUE(g) << g.error().to_string();
  ASSERT_EQ(g->warnings.size(), 1u);
  EXPECT_NE(g->warnings[0].text.find(mixed_rcl + ":2"), std::string::npos) << g->warnings[0].text;

  // A truncated rcl.
  const std::string cut_rcl = temp_path("cut.rcl.gz");
  {
    std::ifstream src(kHeliosRcl, std::ios::binary);
    std::string bytes(30000, '\0');
    src.read(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    std::ofstream(cut_rcl, std::ios::binary) << bytes;
  }
  g = load_game(kHeliosRcg, cut_rcl);
  ASSERT_FALSE(g);
  EXPECT_NE(g.error().to_string().find(cut_rcl + ":"), std::string::npos) << g.error().to_string();
  std::printf("[bad] %s\n", g.error().to_string().c_str());
}

TEST(LogstatsBadInput, BatchGoesOnAndFails) {
  const std::string cut = temp_path("cut2.rcg.gz");
  {
    std::ifstream src(kCyrusRcg, std::ios::binary);
    std::string bytes(50000, '\0');
    src.read(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    std::ofstream(cut, std::ios::binary) << bytes;
  }
  const std::string err = temp_path("batch.err"), out = temp_path("batch.out");
  const std::string cmd = std::string(UNISON_LOGSTATS_BIN) + " " + cut + " " + kFixtures + "/README.md " +
                          kCyrusRcg + " > " + out + " 2> " + err;
  const int rc = std::system(cmd.c_str());
  EXPECT_NE(rc, 0);
  std::ifstream e(err), o(out);
  const std::string errs((std::istreambuf_iterator<char>(e)), {}),
      outs((std::istreambuf_iterator<char>(o)), {});
  std::printf("[batch] exit %d, stderr:\n%s", rc, errs.c_str());
  EXPECT_NE(errs.find(cut + ":"), std::string::npos);
  EXPECT_NE(errs.find("README.md:1"), std::string::npos);
  EXPECT_NE(errs.find("2 of 3 game(s) failed"), std::string::npos);
  EXPECT_NE(outs.find("CYRUS 0 - 1 HELIOS2018"), std::string::npos) << outs;
}

// ------------------------------------------------------------ a hand-built game

namespace {

/// A game in play_on with the ball at `ball` in every show; touches are set by hand.
GameLog hand_game(int n) {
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

void kick(GameLog& g, std::size_t frame, Side side, Unum unum, double bx, double by, double vx = 1,
          double vy = 0) {
  g.frames[frame].players[static_cast<std::size_t>(slot_of(side, unum))].state |= 0x2;
  g.frames[frame - 1].ball = {bx, by, 0, 0};
  g.frames[frame].ball = {bx + vx, by + vy, vx, vy};
}

}  // namespace

TEST(LogstatsHand, EventsKnownByConstruction) {
  GameLog g = hand_game(60);
  kick(g, 2, Side::Left, 7, 0, 0);               // L7 -> L9: pass forward (+x)
  kick(g, 6, Side::Left, 9, 10, 0, 0, -1);       // L9 -> L9 5 m on: dribble
  kick(g, 10, Side::Left, 9, 10, -5);            // L9 -> R4: failed pass, interception by R4
  kick(g, 14, Side::Right, 4, 20, -5, 2, 0);     // R4 (attacks -x) -> R5 at +x: back pass
  kick(g, 18, Side::Right, 5, 25, -5, -3, 0);    // R5 -> R6: forward pass (77.5 m from goal: no shot)
  kick(g, 22, Side::Right, 6, -30, 0, -2.5, 0);  // R6 shoots from 22.5 m: goal at frame 30
  for (std::size_t k = 30; k < 40; ++k) g.frames[k].mode = PlayMode::AfterGoalRight;
  for (std::size_t k = 40; k < 45; ++k) g.frames[k].mode = PlayMode::KickOffLeft;
  kick(g, 45, Side::Left, 10, 0, 0, 0, 1.5);  // kick-off kick L10 -> L10 again 0.5 m later: multi-touch
  kick(g, 47, Side::Left, 10, 0, 0.5, 0, 2);  // then out at the bottom touch line
  for (std::size_t k = 55; k < 60; ++k) g.frames[k].mode = PlayMode::KickInRight;

  const auto touches = detect_touches(g, {false});
  ASSERT_EQ(touches.size(), 8u);
  const auto ev = extract_events(g, touches);
  std::vector<std::string> got;
  for (const auto& e : ev)
    got.push_back(std::string(to_string(e.type)) + " " + side_char(e.from.side) +
                  std::to_string(e.from.unum) + ">" + side_char(e.to.side) + std::to_string(e.to.unum) +
                  (e.success ? " ok" : " fail") +
                  (e.type == EventType::Pass ? std::string(" ") + std::string(to_string(e.direction)) : ""));
  const std::vector<std::string> want = {
      "Pass l7>l9 ok front",   "Dribble l9>l9 ok",      "Pass l9>r4 fail front",
      "Interception r4>l9 ok", "Pass r4>r5 ok back",    "Pass r5>r6 ok front",
      "Shoot r6>n-1 ok",       "MultiTouch l10>l10 ok", "OutOfBounds l10>n-1 fail",
  };
  EXPECT_EQ(got, want);
  const auto s = compute_stats(g, touches, ev);
  EXPECT_EQ(s.teams[0].passes_ok, 1);
  EXPECT_EQ(s.teams[0].passes_failed, 1);
  EXPECT_EQ(s.teams[1].passes_ok, 2);
  EXPECT_EQ(s.teams[1].shots_scored, 1);
  EXPECT_EQ(s.teams[1].interceptions, 1);
  // Possession: L from frame 2 to 13, R from 14 to 29 (then after goal / kick off: neutral), L from 45.
  EXPECT_EQ(s.teams[0].possession_cycles, (14 - 2) + (55 - 45));
  EXPECT_EQ(s.teams[1].possession_cycles, 30 - 14);
  EXPECT_EQ(s.play_on_cycles, 30 + 10);  // frames 0-29 and 45-54
}

TEST(LogstatsHand, ShotTouchedByTheGoalieStillScores) {
  GameLog g = hand_game(20);
  kick(g, 2, Side::Left, 9, 40, 0, 2.5, 0);  // L9 shoots from 12.5 m
  g.frames[6].players[static_cast<std::size_t>(slot_of(Side::Right, 1))].state |= 0x1000;  // R1 tackles it
  g.frames[5].ball = {50, 0, 0, 0};
  for (std::size_t k = 10; k < 20; ++k) g.frames[k].mode = PlayMode::AfterGoalLeft;
  const auto touches = detect_touches(g, {false});
  ASSERT_EQ(touches.size(), 2u);
  const auto ev = extract_events(g, touches);
  ASSERT_EQ(ev.size(), 1u);
  EXPECT_EQ(ev[0].type, EventType::Shoot);
  EXPECT_EQ(ev[0].to, (PlayerId{Side::Right, 1}));
  EXPECT_TRUE(ev[0].success);
  // Without the goal the same shot was saved.
  for (std::size_t k = 10; k < 20; ++k) g.frames[k].mode = PlayMode::GoalKickRight;
  const auto saved = extract_events(g, detect_touches(g, {false}));
  ASSERT_GE(saved.size(), 1u);
  EXPECT_FALSE(saved[0].success);
}

TEST(LogstatsHand, DirectionAndShotGeometry) {
  EXPECT_EQ(direction_of(Side::Left, 0, 0, 10, 1), Direction::Front);
  EXPECT_EQ(direction_of(Side::Left, 0, 0, -10, 1), Direction::Back);
  EXPECT_EQ(direction_of(Side::Left, 0, 0, 1, -10), Direction::Left);  // y down: -y is left facing +x
  EXPECT_EQ(direction_of(Side::Left, 0, 0, 1, 10), Direction::Right);
  EXPECT_EQ(direction_of(Side::Right, 0, 0, -10, 1), Direction::Front);
  EXPECT_EQ(direction_of(Side::Right, 0, 0, 1, 10), Direction::Left);
  EXPECT_TRUE(is_shot(Side::Left, 35, 0, 2.5, 0));
  EXPECT_TRUE(is_shot(Side::Left, 35, 5, 2.5, 0));
  EXPECT_FALSE(is_shot(Side::Left, 35, 0, -2.5, 0));   // away from the goal
  EXPECT_FALSE(is_shot(Side::Left, 35, 0, 2.5, 2.5));  // wide
  EXPECT_FALSE(is_shot(Side::Left, 0, 0, 2.7, 0));     // 52 m out
  EXPECT_FALSE(is_shot(Side::Left, 45, 0, 0.6, 0));    // a dribble touch
  EXPECT_TRUE(is_shot(Side::Right, -35, 0, -2.5, 0.3));
  EXPECT_FALSE(is_shot(Side::Right, -35, 0, 2.5, 0));
  // Reach under decay 0.94: 1.3 m/cycle covers 21.7 m, not 25.
  EXPECT_FALSE(is_shot(Side::Left, 27.5, 0, 1.3, 0));
  EXPECT_TRUE(is_shot(Side::Left, 32.5, 0, 1.3, 0));
  // The game's decay (server_param ball_decay): at 0.9 the same kick covers only 13 m.
  EXPECT_TRUE(is_shot(Side::Left, 40.0, 0, 1.3, 0, 0.9));
  EXPECT_FALSE(is_shot(Side::Left, 32.5, 0, 1.3, 0, 0.9));
}
