#include <ostream>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "unison/logstats/stats.hpp"

namespace unison::logstats {

namespace {

bool wanted(Side s, const OutputOptions& o) { return o.side == Side::Neutral || o.side == s; }

nlohmann::json team_json(const MatchStats& m, Side side) {
  const TeamStats& t = m.team(side);
  nlohmann::json j;
  j["name"] = t.name;
  j["side"] = side == Side::Left ? "left" : "right";
  j["goals"] = t.goals;
  j["possession_percent"] = m.possession(side);
  j["possession_cycles"] = t.possession_cycles;
  j["kicks"] = t.kicks;
  j["kick_faults"] = t.kick_faults;
  j["passes"] = {{"attempted", t.passes},
                 {"successful", t.passes_ok},
                 {"failed", t.passes_failed},
                 {"front", t.passes_by_direction[0]},
                 {"back", t.passes_by_direction[1]},
                 {"left", t.passes_by_direction[2]},
                 {"right", t.passes_by_direction[3]}};
  j["shots"] = {{"total", t.shots}, {"scored", t.shots_scored}};
  j["tackles"] = {{"total", t.tackles}, {"successful", t.tackles_ok}, {"failed", t.tackles_failed}};
  j["catches"] = t.catches;
  j["dribbles"] = t.dribbles;
  j["multi_touches"] = t.multi_touches;
  j["interceptions"] = t.interceptions;
  j["out_of_bounds"] = t.out_of_bounds;
  j["set_pieces"] = {{"kick_off", t.kick_offs},   {"kick_in", t.kick_ins},
                     {"free_kick", t.free_kicks}, {"corner_kick", t.corner_kicks},
                     {"goal_kick", t.goal_kicks}, {"penalty_kick", t.penalty_kicks}};
  j["fouls"] = t.fouls;
  j["offsides"] = t.offsides;
  j["back_passes"] = t.back_passes;
  j["free_kick_faults"] = t.free_kick_faults;
  j["catch_faults"] = t.catch_faults;
  j["yellow_cards"] = t.yellow_cards;
  j["red_cards"] = t.red_cards;
  j["penalty_area_entries"] = t.penalty_area_entries;
  auto& d = j["disconnected"] = nlohmann::json::array();
  for (const auto& [unum, time] : t.disconnected) d.push_back({{"unum", unum}, {"time", time}});
  return j;
}

}  // namespace

nlohmann::json to_json(const MatchStats& s, const OutputOptions& o) {
  nlohmann::json j;
  j["rcg"] = s.rcg;
  if (!s.rcl.empty()) j["rcl"] = s.rcl;
  j["version"] = s.version;
  j["shows"] = s.shows;
  j["last_time"] = s.last_time;
  j["finished"] = s.finished;
  j["result"] = s.result;
  j["kicks_from"] = s.from_rcl ? "rcl+rcg" : "rcg";
  j["score"] = {s.teams[0].goals, s.teams[1].goals};
  j["play_on_cycles"] = s.play_on_cycles;
  j["touches"] = s.touches;
  j["contested_steps"] = s.contested_steps;
  j["neutral_possession_percent"] = s.play_on_cycles > 0 ? 100.0 * s.neutral_cycles / s.play_on_cycles : 0.0;
  j["teams"] = nlohmann::json::array();
  for (Side side : {Side::Left, Side::Right})
    if (wanted(side, o)) j["teams"].push_back(team_json(s, side));
  return j;
}

void write_report(std::ostream& out, const MatchStats& s, const OutputOptions& o) {
  out << fmt::format("{}{}\n", s.rcg, s.rcl.empty() ? "" : "  +  " + s.rcl);
  out << fmt::format("  {} {} - {} {}   (rcg v{}, {} shows, last cycle {}{}; kicks from {})\n",
                     s.teams[0].name, s.teams[0].goals, s.teams[1].goals, s.teams[1].name, s.version, s.shows,
                     s.last_time, s.finished ? "" : ", partial", s.from_rcl ? "rcl+rcg" : "rcg state bits");
  out << fmt::format(
      "  play_on cycles {}, nobody in possession {:.1f}%, {} touches, {} steps touched by both teams\n",
      s.play_on_cycles, s.play_on_cycles > 0 ? 100.0 * s.neutral_cycles / s.play_on_cycles : 0.0, s.touches,
      s.contested_steps);
  auto row = [&](std::string_view label, auto get) {
    out << fmt::format("  {:<26}", label);
    for (Side side : {Side::Left, Side::Right})
      if (wanted(side, o)) out << fmt::format("{:>18}", get(side));
    out << '\n';
  };
  row("", [&](Side side) { return s.team(side).name; });
  row("goals", [&](Side side) { return std::to_string(s.team(side).goals); });
  row("possession %", [&](Side side) { return fmt::format("{:.1f}", s.possession(side)); });
  row("kicks (faults)",
      [&](Side side) { return fmt::format("{} ({})", s.team(side).kicks, s.team(side).kick_faults); });
  row("passes ok / failed",
      [&](Side side) { return fmt::format("{} / {}", s.team(side).passes_ok, s.team(side).passes_failed); });
  row("  front/back/left/right", [&](Side side) {
    const auto& d = s.team(side).passes_by_direction;
    return fmt::format("{}/{}/{}/{}", d[0], d[1], d[2], d[3]);
  });
  row("shots (goals)",
      [&](Side side) { return fmt::format("{} ({})", s.team(side).shots, s.team(side).shots_scored); });
  row("tackles ok / failed", [&](Side side) {
    return fmt::format("{} / {}", s.team(side).tackles_ok, s.team(side).tackles_failed);
  });
  row("dribbles", [&](Side side) { return std::to_string(s.team(side).dribbles); });
  row("interceptions", [&](Side side) { return std::to_string(s.team(side).interceptions); });
  row("goalie catches", [&](Side side) { return std::to_string(s.team(side).catches); });
  row("penalty-area entries", [&](Side side) { return std::to_string(s.team(side).penalty_area_entries); });
  row("kick-offs / kick-ins",
      [&](Side side) { return fmt::format("{} / {}", s.team(side).kick_offs, s.team(side).kick_ins); });
  row("free kicks / corners",
      [&](Side side) { return fmt::format("{} / {}", s.team(side).free_kicks, s.team(side).corner_kicks); });
  row("goal kicks / penalties",
      [&](Side side) { return fmt::format("{} / {}", s.team(side).goal_kicks, s.team(side).penalty_kicks); });
  row("fouls / offsides",
      [&](Side side) { return fmt::format("{} / {}", s.team(side).fouls, s.team(side).offsides); });
  row("yellow / red cards",
      [&](Side side) { return fmt::format("{} / {}", s.team(side).yellow_cards, s.team(side).red_cards); });
  row("disconnected", [&](Side side) {
    std::string d;
    for (const auto& [unum, time] : s.team(side).disconnected)
      d += fmt::format("{}{}@{}", d.empty() ? "" : ",", unum, time);
    return d.empty() ? std::string("-") : d;
  });
}

void write_events_csv(std::ostream& out, const std::vector<Event>& events, const OutputOptions& o) {
  auto side_name = [](Side s) { return s == Side::Left ? "left" : s == Side::Right ? "right" : "neutral"; };
  out << "Type,Side1,Unum1,Time1,Mode1,X1,Y1,Side2,Unum2,Time2,X2,Y2,Success\n";
  for (const auto& e : events) {
    if (!wanted(e.from.side, o)) continue;
    out << fmt::format("{},{},{},{},{},{:g},{:g},{},{},{},{:g},{:g},{}\n", to_string(e.type),
                       side_name(e.from.side), e.from.unum, e.time1, to_string(e.mode1), e.x1, e.y1,
                       side_name(e.to.side), e.to.unum, e.time2, e.x2, e.y2, e.success ? "true" : "false");
  }
}

}  // namespace unison::logstats
