#include "unison/passstats/passstats.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <ostream>
#include <set>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

namespace unison::passstats {

namespace fs = std::filesystem;
using logstats::DecisionRecord;
using logstats::Event;
using logstats::EventType;

// ------------------------------------------------------------------ finding games

namespace {

bool ends_with_any(const std::string& s, std::initializer_list<std::string_view> exts) {
  return std::any_of(exts.begin(), exts.end(), [&](std::string_view e) { return s.ends_with(e); });
}
bool is_rcg(const fs::path& p) {
  const std::string name = p.filename().string();
  return ends_with_any(name, {".rcg", ".rcg.gz"}) && !name.starts_with("incomplete.");
}
bool is_rcl(const fs::path& p) {
  const std::string name = p.filename().string();
  return ends_with_any(name, {".rcl", ".rcl.gz"}) && !name.starts_with("incomplete.");
}
bool is_jsonl(const fs::path& p) { return ends_with_any(p.filename().string(), {".jsonl", ".jsonl.gz"}); }

std::string stem_of_log(const fs::path& p) {
  std::string name = p.filename().string();
  for (std::string_view ext : {".gz", ".rcg", ".rcl"})
    if (name.ends_with(ext)) name.resize(name.size() - ext.size());
  return name;
}

double share(long k, long n) { return n > 0 ? static_cast<double>(k) / static_cast<double>(n) : 0.0; }
}  // namespace

std::vector<GameFiles> find_games(const std::vector<std::string>& roots, std::vector<std::string>& notes) {
  struct Dir {
    std::vector<fs::path> rcgs, rcls, jsonls;
  };
  std::map<fs::path, Dir> dirs;
  std::vector<fs::path> lone_rcgs;
  for (const auto& root : roots) {
    std::error_code ec;
    const fs::path r(root);
    if (fs::is_regular_file(r, ec)) {
      if (is_rcg(r))
        lone_rcgs.push_back(r);
      else
        notes.push_back(root + ": not an rcg file nor a folder, skipped");
      continue;
    }
    if (!fs::is_directory(r, ec)) {
      notes.push_back(root + ": no such file or folder");
      continue;
    }
    dirs[r];
    for (fs::recursive_directory_iterator it(r, fs::directory_options::skip_permission_denied, ec), end;
         !ec && it != end; it.increment(ec)) {
      const fs::path& p = it->path();
      if (it->is_directory(ec)) {
        dirs[p];
        continue;
      }
      if (is_rcg(p))
        dirs[p.parent_path()].rcgs.push_back(p);
      else if (is_rcl(p))
        dirs[p.parent_path()].rcls.push_back(p);
      else if (is_jsonl(p))
        dirs[p.parent_path()].jsonls.push_back(p);
    }
    if (ec) notes.push_back(root + ": " + ec.message());
  }
  std::map<fs::path, GameFiles> games;  // game folder (one rcg) -> files
  std::vector<GameFiles> extra;         // folders with several rcgs: one game per rcg
  for (auto& [dir, d] : dirs) {
    std::sort(d.rcgs.begin(), d.rcgs.end());
    if (d.rcgs.empty()) continue;
    auto rcl_for = [&](const fs::path& rcg) -> std::string {
      for (const auto& l : d.rcls)
        if (stem_of_log(l) == stem_of_log(rcg)) return l.string();
      return d.rcgs.size() == 1 && d.rcls.size() == 1 ? d.rcls.front().string() : std::string();
    };
    if (d.rcgs.size() == 1) {
      games[dir] = GameFiles{dir.string(), d.rcgs.front().string(), rcl_for(d.rcgs.front()), {}};
    } else {
      notes.push_back(fmt::format("{}: {} rcg files in one folder: analysed without decision logs",
                                  dir.string(), d.rcgs.size()));
      for (const auto& rcg : d.rcgs) extra.push_back(GameFiles{dir.string(), rcg.string(), rcl_for(rcg), {}});
    }
  }
  // Each decision log belongs to the nearest folder above it (itself included) that is a game.
  for (auto& [dir, d] : dirs) {
    if (d.jsonls.empty()) continue;
    GameFiles* owner = nullptr;
    bool blocked = false;
    for (fs::path p = dir; !p.empty(); p = p.parent_path()) {
      if (auto it = games.find(p); it != games.end()) {
        owner = &it->second;
        break;
      }
      if (auto it = dirs.find(p); it != dirs.end() && it->second.rcgs.size() > 1) {
        blocked = true;
        break;
      }
      if (p == p.parent_path()) break;
    }
    if (!owner) {
      if (!blocked)
        notes.push_back(
            fmt::format("{}: {} decision log(s) without a game log, skipped", dir.string(), d.jsonls.size()));
      continue;
    }
    for (const auto& j : d.jsonls) owner->decision_logs.push_back(j.string());
  }
  std::vector<GameFiles> out;
  for (auto& [dir, g] : games) {
    std::sort(g.decision_logs.begin(), g.decision_logs.end());
    out.push_back(std::move(g));
  }
  for (auto& g : extra) out.push_back(std::move(g));
  for (const auto& r : lone_rcgs) {
    const bool known =
        std::any_of(out.begin(), out.end(), [&](const GameFiles& g) { return fs::path(g.rcg) == r; });
    if (known) continue;
    GameFiles g{r.parent_path().string(), r.string(), {}, {}};
    for (const char* ext : {".rcl", ".rcl.gz"}) {
      const fs::path l = r.parent_path() / (stem_of_log(r) + ext);
      std::error_code ec;
      if (fs::exists(l, ec)) g.rcl = l.string();
    }
    out.push_back(std::move(g));
  }
  std::sort(out.begin(), out.end(), [](const GameFiles& a, const GameFiles& b) { return a.rcg < b.rcg; });
  return out;
}

// ------------------------------------------------------------------ per game

std::string_view to_string(PassOutcome o) {
  switch (o) {
    case PassOutcome::Matched: return "matched";
    case PassOutcome::NobodyExpected: return "nobody_expected";
    case PassOutcome::OtherExpected: return "other_expected";
    case PassOutcome::Unplanned: return "unplanned";
    case PassOutcome::NoRecord: return "no_record";
  }
  return "?";
}

double PassMatchStats::quotient() const {
  return planned > 0 ? static_cast<double>(matched) / static_cast<double>(planned) : std::nan("");
}

PassMatchStats& PassMatchStats::operator+=(const PassMatchStats& o) {
  passes += o.passes;
  completed += o.completed;
  failed += o.failed;
  planned += o.planned;
  matched += o.matched;
  nobody += o.nobody;
  other_expected += o.other_expected;
  several += o.several;
  unplanned += o.unplanned;
  no_record += o.no_record;
  chosen_received += o.chosen_received;
  planned_breakdown += o.planned_breakdown;
  matched_breakdown += o.matched_breakdown;
  return *this;
}

Go2BallStats& Go2BallStats::operator+=(const Go2BallStats& o) {
  cycles += o.cycles;
  for (std::size_t i = 0; i < 3; ++i) {
    handling[i] += o.handling[i];
    go2ball[i] += o.go2ball[i];
  }
  runs += o.runs;
  run_cycles += o.run_cycles;
  go2ball_runs += o.go2ball_runs;
  go2ball_run_cycles += o.go2ball_run_cycles;
  stuck_cycles += o.stuck_cycles;
  stuck_chosen += o.stuck_chosen;
  stuck_self += o.stuck_self;
  assignment_cycles += o.assignment_cycles;
  missing += o.missing;
  return *this;
}

namespace {

using TeamLogs = std::array<const DecisionLog*, kMaxPlayers + 1>;  // by unum, [0] unused

void check_passes(const GameLog& game, const std::vector<Event>& events, Side side, const TeamLogs& logs,
                  const AnalysisOptions& opt, TeamResult& team, std::vector<PassCheck>& checks) {
  for (const Event& e : events) {
    if (e.type != EventType::Pass || e.from.side != side) continue;
    PassCheck c;
    c.t = e.time1;
    c.passer = e.from;
    c.to = e.to;
    c.completed = e.success;
    c.in_breakdown = game.in_breakdown(c.t);
    PassMatchStats& s = team.pass;
    ++s.passes;
    ++(c.completed ? s.completed : s.failed);
    const DecisionLog* own = logs[static_cast<std::size_t>(c.passer.unum)];
    const DecisionRecord* r = own ? own->at(c.t) : nullptr;
    if (!r) {
      c.outcome = PassOutcome::NoRecord;
      ++s.no_record;
    } else if (r->task != Task::Pass2Player || !r->partner) {
      c.outcome = PassOutcome::Unplanned;
      ++s.unplanned;
    } else {
      c.chosen = *r->partner;
      for (Unum u = 1; u <= kMaxPlayers; ++u) {
        const DecisionLog* l = logs[static_cast<std::size_t>(u)];
        if (u == c.passer.unum || !l) continue;
        for (Cycle t = c.t - opt.window; t <= c.t + opt.window; ++t) {
          const DecisionRecord* q = l->at(t);
          if (q && q->task == Task::ReceivePass && q->partner && *q->partner == c.passer.unum) {
            c.expecting.push_back(u);
            break;
          }
        }
      }
      ++s.planned;
      if (c.in_breakdown) ++s.planned_breakdown;
      if (c.expecting.size() > 1) ++s.several;
      if (std::find(c.expecting.begin(), c.expecting.end(), *c.chosen) != c.expecting.end()) {
        c.outcome = PassOutcome::Matched;
        ++s.matched;
        if (c.in_breakdown) ++s.matched_breakdown;
      } else if (c.expecting.empty()) {
        c.outcome = PassOutcome::NobodyExpected;
        ++s.nobody;
      } else {
        c.outcome = PassOutcome::OtherExpected;
        ++s.other_expected;
      }
      if (c.completed && c.to.side == side && c.to.unum == *c.chosen) ++s.chosen_received;
    }
    checks.push_back(std::move(c));
  }
}

void count_go2ball(const std::vector<Cycle>& play_on, const TeamLogs& logs, Go2BallStats& g) {
  std::array<long, kMaxPlayers + 1> run{}, go_run{};
  auto close = [&](Unum u) {
    const auto i = static_cast<std::size_t>(u);
    if (run[i] > 0) {
      ++g.runs;
      g.run_cycles += run[i];
    }
    if (go_run[i] > 0) {
      ++g.go2ball_runs;
      g.go2ball_run_cycles += go_run[i];
    }
    run[i] = go_run[i] = 0;
  };
  auto close_all = [&] {
    for (Unum u = 1; u <= kMaxPlayers; ++u) close(u);
  };
  Cycle prev = -2;
  for (const Cycle t : play_on) {
    std::array<const DecisionRecord*, kMaxPlayers + 1> rec{};
    int present = 0, logged = 0;
    for (Unum u = 1; u <= kMaxPlayers; ++u) {
      const DecisionLog* l = logs[static_cast<std::size_t>(u)];
      if (!l) continue;
      ++logged;
      rec[static_cast<std::size_t>(u)] = l->at(t);
      if (rec[static_cast<std::size_t>(u)]) ++present;
    }
    if (present == 0) {  // the team logged nothing at t: not a cycle of its statistics
      close_all();
      prev = -2;
      continue;
    }
    if (t != prev + 1) close_all();
    prev = t;
    ++g.cycles;
    g.missing += logged - present;
    int handling = 0, go = 0;
    bool any_stuck = false, stuck_chosen = false, stuck_self = false, any_assignment = false;
    for (Unum u = 1; u <= kMaxPlayers; ++u) {
      const DecisionRecord* r = rec[static_cast<std::size_t>(u)];
      const auto i = static_cast<std::size_t>(u);
      const bool h = r && r->task && is_ball_handling(*r->task);
      const bool gb = r && r->task == Task::Go2Ball;
      handling += h;
      go += gb;
      if (h)
        ++run[i];
      else if (run[i] > 0) {
        ++g.runs;
        g.run_cycles += run[i];
        run[i] = 0;
      }
      if (gb)
        ++go_run[i];
      else if (go_run[i] > 0) {
        ++g.go2ball_runs;
        g.go2ball_run_cycles += go_run[i];
        go_run[i] = 0;
      }
      if (!r) continue;
      if (r->assignment) any_assignment = true;
      if (r->stuck.value_or(false)) {
        any_stuck = true;
        if (gb) stuck_self = true;
        for (Unum v = 1; v <= kMaxPlayers && !stuck_chosen; ++v) {
          const DecisionRecord* o = rec[static_cast<std::size_t>(v)];
          if (v == u || !o || !o->assignment) continue;
          for (const auto& a : *o->assignment)
            if (a.unum == u && a.task == Task::Go2Ball) stuck_chosen = true;
        }
      }
    }
    ++g.handling[static_cast<std::size_t>(std::min(handling, 2))];
    ++g.go2ball[static_cast<std::size_t>(std::min(go, 2))];
    g.stuck_cycles += any_stuck;
    g.stuck_chosen += stuck_chosen;
    g.stuck_self += stuck_self;
    g.assignment_cycles += any_assignment;
  }
  close_all();
}

}  // namespace

GameResult analyse_game(const GameLog& game, const std::vector<Event>& events,
                        const std::vector<DecisionLog>& logs, const AnalysisOptions& options) {
  GameResult out;
  out.rcg = game.rcg_path;
  out.last_time = game.frames.empty() ? 0 : game.frames.back().time;
  out.breakdowns = game.breakdowns;
  std::array<TeamLogs, 2> by_side{};
  for (const DecisionLog& l : logs) {
    if (l.side == Side::Neutral || l.unum < 1 || l.unum > kMaxPlayers) continue;
    const int s = l.side == Side::Right ? 1 : 0;
    auto& slot = by_side[static_cast<std::size_t>(s)][static_cast<std::size_t>(l.unum)];
    if (slot) {
      out.warnings.push_back(fmt::format("{}: a second decision log of {} {} (first: {}), ignored", l.path,
                                         side_char(l.side), l.unum, slot->path));
      continue;
    }
    if (!l.team.empty() && l.team != game.team_name(l.side))
      out.warnings.push_back(
          fmt::format("{}: team '{}' plays as '{}' in the rcg", l.path, l.team, game.team_name(l.side)));
    slot = &l;
    TeamResult& t = out.teams[static_cast<std::size_t>(s)];
    ++t.logs;
    for (const auto& r : l.records) {
      if (t.strategy.empty() && !r.strategy.empty()) t.strategy = r.strategy;
      if (!t.comm && r.comm) t.comm = r.comm;
      if (!t.strategy.empty() && t.comm) break;
    }
  }
  // The play_on cycles: times whose last show is play_on.
  std::vector<Cycle> play_on;
  for (std::size_t i = 0; i < game.frames.size(); ++i) {
    const auto& f = game.frames[i];
    const bool last_of_time = i + 1 == game.frames.size() || game.frames[i + 1].time != f.time;
    if (last_of_time && f.mode == PlayMode::PlayOn && (play_on.empty() || play_on.back() != f.time))
      play_on.push_back(f.time);
  }
  for (int s = 0; s < 2; ++s) {
    TeamResult& t = out.teams[static_cast<std::size_t>(s)];
    t.side = s == 0 ? Side::Left : Side::Right;
    t.name = game.team_name(t.side);
    t.goals = s == 0 ? game.score_l : game.score_r;
    t.conceded = s == 0 ? game.score_r : game.score_l;
    if (t.logs == 0) continue;
    check_passes(game, events, t.side, by_side[static_cast<std::size_t>(s)], options, t, out.checks);
    count_go2ball(play_on, by_side[static_cast<std::size_t>(s)], t.go);
  }
  return out;
}

Expected<GameResult> analyse_files(const GameFiles& files, const AnalysisOptions& options) {
  logstats::LoadOptions lo;
  lo.lenient = true;
  std::vector<std::string> warnings;
  auto game = logstats::load_game(files.rcg, files.rcl, lo);
  if (!game && !files.rcl.empty()) {
    // A bad rcl should not cost the game: kicks then come from the rcg state bits.
    warnings.push_back(game.error().to_string() + " (rcl not used)");
    game = logstats::load_game(files.rcg, {}, lo);
  }
  if (!game) return unexpected(game.error());
  for (const auto& w : game->warnings) warnings.push_back(w.text);
  const auto touches = logstats::detect_touches(*game);
  const auto events = logstats::extract_events(*game, touches);
  std::vector<DecisionLog> logs;
  logstats::DecisionReadOptions ro = logstats::kStatisticsRead;
  ro.world = false;
  for (const auto& path : files.decision_logs) {
    auto l = logstats::read_decision_log(path, ro);
    if (!l) {
      warnings.push_back(l.error().to_string());
      continue;
    }
    for (const auto& w : l->warnings) warnings.push_back(w.text);
    logs.push_back(std::move(*l));
  }
  GameResult r = analyse_game(*game, events, logs, options);
  r.dir = files.dir;
  warnings.insert(warnings.end(), r.warnings.begin(), r.warnings.end());
  r.warnings = std::move(warnings);
  return r;
}

// ------------------------------------------------------------------ over games

std::vector<TeamAggregate> aggregate(const std::vector<GameResult>& games) {
  std::vector<TeamAggregate> out;
  auto find = [&](const std::string& name) -> TeamAggregate& {
    for (auto& a : out)
      if (a.name == name) return a;
    out.push_back(TeamAggregate{});
    out.back().name = name;
    return out.back();
  };
  for (const GameResult& g : games) {
    for (const TeamResult& t : g.teams) {
      TeamAggregate& a = find(t.name);
      ++a.games;
      a.goals.push_back(t.goals);
      a.conceded.push_back(t.conceded);
      if (t.logs == 0) continue;
      ++a.games_logged;
      a.pass += t.pass;
      a.go += t.go;
      if (t.pass.planned > 0) a.quotients.push_back(t.pass.quotient());
      if (t.go.cycles > 0) a.one_handler.push_back(share(t.go.handling[1], t.go.cycles));
    }
  }
  for (auto& a : out) {
    a.goals_ci = mean_ci(a.goals);
    a.conceded_ci = mean_ci(a.conceded);
    a.quotient_ci = mean_ci(a.quotients);
    a.one_handler_ci = mean_ci(a.one_handler);
    a.quotient_pooled = wilson(a.pass.matched, a.pass.planned);
  }
  return out;
}

namespace {

nlohmann::json pass_json(const PassMatchStats& p) {
  nlohmann::json j{{"passes", p.passes},
                   {"completed", p.completed},
                   {"failed", p.failed},
                   {"planned", p.planned},
                   {"matched", p.matched},
                   {"nobody_expected", p.nobody},
                   {"other_expected", p.other_expected},
                   {"several_expected", p.several},
                   {"unplanned", p.unplanned},
                   {"no_record", p.no_record},
                   {"chosen_received", p.chosen_received},
                   {"planned_in_breakdown", p.planned_breakdown},
                   {"matched_in_breakdown", p.matched_breakdown}};
  j["quotient"] = p.planned > 0 ? nlohmann::json(p.quotient()) : nlohmann::json(nullptr);
  return j;
}

nlohmann::json go_json(const Go2BallStats& g, double cycle_seconds) {
  auto shares = [&](const std::array<long, 3>& a) {
    return nlohmann::json{share(a[0], g.cycles), share(a[1], g.cycles), share(a[2], g.cycles)};
  };
  return {
      {"cycles", g.cycles},
      {"handling_cycles", g.handling},
      {"handling_share", shares(g.handling)},
      {"go2ball_cycles", g.go2ball},
      {"go2ball_share", shares(g.go2ball)},
      {"runs", g.runs},
      {"run_cycles", g.run_cycles},
      {"mean_run_s",
       g.runs > 0 ? cycle_seconds * static_cast<double>(g.run_cycles) / static_cast<double>(g.runs) : 0.0},
      {"go2ball_runs", g.go2ball_runs},
      {"mean_go2ball_run_s", g.go2ball_runs > 0 ? cycle_seconds * static_cast<double>(g.go2ball_run_cycles) /
                                                      static_cast<double>(g.go2ball_runs)
                                                : 0.0},
      {"stuck_cycles", g.stuck_cycles},
      {"stuck_chosen_cycles", g.stuck_chosen},
      {"stuck_chosen_share", share(g.stuck_chosen, g.cycles)},
      {"stuck_self_go2ball_cycles", g.stuck_self},
      {"stuck_self_share", share(g.stuck_self, g.cycles)},
      {"assignment_cycles", g.assignment_cycles},
      {"missing_player_cycles", g.missing}};
}

nlohmann::json ci_json(const MeanCI& m) {
  return {{"n", m.n}, {"mean", m.mean}, {"sd", m.sd}, {"ci95", {m.lo(), m.hi()}}};
}

}  // namespace

nlohmann::json to_json(const GameResult& g) {
  nlohmann::json teams = nlohmann::json::array();
  for (const auto& t : g.teams) {
    nlohmann::json j{{"side", std::string(1, side_char(t.side))},
                     {"name", t.name},
                     {"goals", t.goals},
                     {"conceded", t.conceded},
                     {"decision_logs", t.logs}};
    if (!t.strategy.empty()) j["strategy"] = t.strategy;
    if (t.comm) j["comm"] = *t.comm;
    if (t.logs > 0) {
      j["pass"] = pass_json(t.pass);
      j["go2ball"] = go_json(t.go, 0.1);
    }
    teams.push_back(std::move(j));
  }
  nlohmann::json checks = nlohmann::json::array();
  for (const auto& c : g.checks) {
    nlohmann::json j{{"t", c.t},
                     {"side", std::string(1, side_char(c.passer.side))},
                     {"passer", c.passer.unum},
                     {"to", fmt::format("{}{}", side_char(c.to.side), c.to.unum)},
                     {"completed", c.completed},
                     {"outcome", std::string(to_string(c.outcome))},
                     {"expecting", c.expecting},
                     {"in_breakdown", c.in_breakdown}};
    j["chosen"] = c.chosen ? nlohmann::json(*c.chosen) : nlohmann::json(nullptr);
    checks.push_back(std::move(j));
  }
  nlohmann::json bd = nlohmann::json::array();
  for (const auto& b : g.breakdowns) bd.push_back({b.start, b.end});
  return {{"dir", g.dir},   {"rcg", g.rcg},     {"last_time", g.last_time}, {"breakdowns", bd},
          {"teams", teams}, {"passes", checks}, {"warnings", g.warnings}};
}

nlohmann::json to_json(const TeamAggregate& a, double cycle_seconds) {
  nlohmann::json j{{"name", a.name},
                   {"games", a.games},
                   {"games_with_decision_logs", a.games_logged},
                   {"goals_per_game", ci_json(a.goals_ci)},
                   {"conceded_per_game", ci_json(a.conceded_ci)}};
  if (a.games_logged > 0) {
    j["pass"] = pass_json(a.pass);
    j["pass"]["quotient_pooled"] = {{"p", a.quotient_pooled.p},
                                    {"ci95", {a.quotient_pooled.lo, a.quotient_pooled.hi}}};
    j["pass"]["quotient_per_game"] = ci_json(a.quotient_ci);
    j["go2ball"] = go_json(a.go, cycle_seconds);
    j["go2ball"]["one_handler_per_game"] = ci_json(a.one_handler_ci);
  }
  return j;
}

void write_report(std::ostream& out, const std::vector<GameResult>& games,
                  const std::vector<TeamAggregate>& teams, bool per_game, double cycle_seconds) {
  if (per_game) {
    for (const auto& g : games) {
      out << fmt::format("{}: {} {} - {} {} (t={}, {} breakdown window(s))\n", g.rcg, g.teams[0].name,
                         g.teams[0].goals, g.teams[1].goals, g.teams[1].name, g.last_time,
                         g.breakdowns.size());
      for (const auto& t : g.teams) {
        if (t.logs == 0) continue;
        const auto& p = t.pass;
        out << fmt::format(
            "  {:<12} passes {:>3} (planned {:>3}, matched {:>3}{}), ball-handling 0/1/>1 "
            "{:.1f}/{:.1f}/{:.1f}%\n",
            t.name, p.passes, p.planned, p.matched,
            p.planned > 0 ? fmt::format(" = {:.1f}%", 100 * p.quotient()) : std::string(),
            100 * share(t.go.handling[0], t.go.cycles), 100 * share(t.go.handling[1], t.go.cycles),
            100 * share(t.go.handling[2], t.go.cycles));
      }
    }
    out << "\n";
  }
  out << fmt::format("{} game(s)\n", games.size());
  for (const auto& a : teams) {
    out << fmt::format("\n{}: {} game(s), goals per game {} (conceded {})\n", a.name, a.games,
                       format_ci(a.goals_ci), format_ci(a.conceded_ci));
    if (a.games_logged == 0) {
      out << "  no decision logs: no pass-match or go2ball figures\n";
      continue;
    }
    const auto& p = a.pass;
    out << fmt::format(
        "  passes played {} (completed {}, failed {}); chosen by pass2player: {}; unplanned {}; "
        "no record {}\n",
        p.passes, p.completed, p.failed, p.planned, p.unplanned, p.no_record);
    if (p.planned > 0) {
      out << fmt::format(
          "  pass-match quotient {:.1f}% ({}/{}, 95% CI {:.1f}-{:.1f}%; per game {})\n",
          100 * a.quotient_pooled.p, p.matched, p.planned, 100 * a.quotient_pooled.lo,
          100 * a.quotient_pooled.hi,
          a.quotient_ci.n > 0
              ? (a.quotient_ci.n > 1
                     ? fmt::format("{:.1f}% +- {:.1f}", 100 * a.quotient_ci.mean, 100 * a.quotient_ci.half)
                     : fmt::format("{:.1f}%", 100 * a.quotient_ci.mean))
              : std::string("-"));
      out << fmt::format(
          "    not matched: nobody expected {}, another teammate expected {}; expected by >1: {}; "
          "chosen partner received {}\n",
          p.nobody, p.other_expected, p.several, p.chosen_received);
      if (p.planned_breakdown > 0)
        out << fmt::format("    during comm breakdowns: {}/{} = {:.1f}%, outside: {}/{}\n",
                           p.matched_breakdown, p.planned_breakdown,
                           100.0 * share(p.matched_breakdown, p.planned_breakdown),
                           p.matched - p.matched_breakdown, p.planned - p.planned_breakdown);
    }
    const auto& g = a.go;
    out << fmt::format(
        "  play_on cycles {}; players with a ball-handling task 0/1/>1: {:.2f}% / {:.2f}% / {:.2f}%\n",
        g.cycles, 100 * share(g.handling[0], g.cycles), 100 * share(g.handling[1], g.cycles),
        100 * share(g.handling[2], g.cycles));
    // Games differ by more than their cycles suggest (0.55 points SD per game over 40 games of the
    // same binaries): the per-game mean and its interval say what a difference between runs means.
    if (a.one_handler_ci.n > 1)
      out << fmt::format("    exactly one per game {:.2f}% +- {:.2f} (95% CI, {} games)\n",
                         100 * a.one_handler_ci.mean, 100 * a.one_handler_ci.half, a.one_handler_ci.n);
    out << fmt::format("    go2ball only 0/1/>1: {:.2f}% / {:.2f}% / {:.2f}%\n",
                       100 * share(g.go2ball[0], g.cycles), 100 * share(g.go2ball[1], g.cycles),
                       100 * share(g.go2ball[2], g.cycles));
    out << fmt::format(
        "  mean uninterrupted ball handling {:.2f} s ({} runs), go2ball {:.2f} s ({} runs)\n",
        g.runs > 0 ? cycle_seconds * static_cast<double>(g.run_cycles) / static_cast<double>(g.runs) : 0.0,
        g.runs,
        g.go2ball_runs > 0
            ? cycle_seconds * static_cast<double>(g.go2ball_run_cycles) / static_cast<double>(g.go2ball_runs)
            : 0.0,
        g.go2ball_runs);
    out << fmt::format(
        "  stuck player chosen for go2ball by a teammate: {:.2f}% of the time ({} cycles; {} with a "
        "stuck player; it chose go2ball itself {:.2f}%){}\n",
        100 * share(g.stuck_chosen, g.cycles), g.stuck_chosen, g.stuck_cycles,
        100 * share(g.stuck_self, g.cycles),
        g.assignment_cycles == 0 ? " [no assignment field in the logs]" : "");
    if (g.missing > 0) out << fmt::format("  player-cycles without a decision record: {}\n", g.missing);
  }
}

}  // namespace unison::passstats
