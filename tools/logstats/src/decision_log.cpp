#include "unison/logstats/decision_log.hpp"

#include <algorithm>
#include <array>
#include <utility>

#include <nlohmann/json.hpp>

#include "record_lines.hpp"

namespace unison::logstats {
namespace {

constexpr std::array<std::pair<Task, std::string_view>, 14> kTaskNames{{
    {Task::None, "none"},
    {Task::Go2Ball, "go2ball"},
    {Task::Shoot2Goal, "shoot2goal"},
    {Task::Pass2Player, "pass2player"},
    {Task::Dribble, "dribble"},
    {Task::ClearBall, "clear_ball"},
    {Task::ReceivePass, "receive_pass"},
    {Task::Offer4Pass, "offer4pass"},
    {Task::GoHome, "gohome"},
    {Task::GetUnstuck, "get_unstuck"},
    {Task::Block, "block"},
    {Task::Mark, "mark"},
    {Task::Goalie, "goalie"},
    {Task::SetPlay, "set_play"},
}};

using nlohmann::json;

std::optional<int> opt_int(const json& j, const char* key) {
  const auto it = j.find(key);
  if (it == j.end() || it->is_null()) return std::nullopt;
  if (!it->is_number_integer())
    throw std::runtime_error(std::string("field '") + key + "' is not an integer");
  return it->get<int>();
}
std::optional<bool> opt_bool(const json& j, const char* key) {
  const auto it = j.find(key);
  if (it == j.end() || it->is_null()) return std::nullopt;
  if (!it->is_boolean()) throw std::runtime_error(std::string("field '") + key + "' is not a boolean");
  return it->get<bool>();
}
double num(const json& j, const char* key, const char* parent) {
  const auto it = j.find(key);
  if (it == j.end() || !it->is_number())
    throw std::runtime_error(std::string("field '") + parent + "." + key + "' is missing or not a number");
  return it->get<double>();
}

/// The fields no statistics reads (`players` is most of a line's bytes): dropped while parsing.
bool skip_key(const json& key) {
  return key == "players" || key == "commands" || key == "reach" || key == "target";
}

}  // namespace

std::string_view to_string(Task t) {
  if (t == Task::Other) return "other";
  for (const auto& [task, name] : kTaskNames)
    if (task == t) return name;
  return "other";
}

Task task_from_string(std::string_view s) {
  for (const auto& [task, name] : kTaskNames)
    if (name == s) return task;
  return Task::Other;
}

const DecisionRecord* DecisionLog::at(Cycle t) const {
  if (t < first) return nullptr;
  const auto i = static_cast<std::size_t>(t - first);
  if (i >= index.size() || index[i] < 0) return nullptr;
  return &records[static_cast<std::size_t>(index[i])];
}

void DecisionLog::build_index() {
  index.clear();
  first = 0;
  if (records.empty()) return;
  Cycle lo = records.front().t, hi = lo;
  for (const auto& r : records) {
    lo = std::min(lo, r.t);
    hi = std::max(hi, r.t);
  }
  first = lo;
  index.assign(static_cast<std::size_t>(hi - lo + 1), -1);
  for (std::size_t i = 0; i < records.size(); ++i)
    index[static_cast<std::size_t>(records[i].t - lo)] = static_cast<std::int32_t>(i);
}

Expected<DecisionRecord> parse_decision_line(std::string_view line, const DecisionReadOptions& options) {
  const bool world = options.world;
  json j;
  try {
    j = json::parse(line.begin(), line.end(), [world](int depth, json::parse_event_t event, json& parsed) {
      if (depth == 1 && event == json::parse_event_t::key) {
        if (skip_key(parsed)) return false;
        if (!world && (parsed == "self" || parsed == "ball")) return false;
      }
      return true;
    });
  } catch (const json::exception& e) {
    // nlohmann's messages name the byte offset ("syntax error while parsing object - unexpected
    // end of input; expected '}'"): the caller adds file:line.
    std::string what = e.what();
    if (const auto p = what.find("] "); p != std::string::npos) what = what.substr(p + 2);
    return unexpected("not a JSON object: " + what);
  }
  if (!j.is_object()) return unexpected("not a JSON object");
  DecisionRecord r;
  try {
    const auto t = j.find("t");
    if (t == j.end() || !t->is_number_integer()) return unexpected("no integer field 't'");
    if (t->get<std::int64_t>() < 0 || t->get<std::int64_t>() > 1000000)
      return unexpected("field 't' out of range 0..1000000");
    r.t = t->get<Cycle>();
    const auto side = j.find("side");
    if (side == j.end() || !side->is_string() || (*side != "l" && *side != "r"))
      return unexpected("field 'side' must be \"l\" or \"r\"");
    r.side = *side == "l" ? Side::Left : Side::Right;
    const auto unum = j.find("unum");
    if (unum == j.end() || !unum->is_number_integer() || unum->get<int>() < 1 ||
        unum->get<int>() > kMaxPlayers)
      return unexpected("field 'unum' must be an integer 1..11");
    r.unum = unum->get<Unum>();
    if (const auto m = j.find("mode"); m != j.end() && m->is_string())
      r.mode = play_mode_from_string(m->get<std::string>());
    if (const auto task = j.find("task"); task != j.end() && !task->is_null()) {
      if (!task->is_string()) return unexpected("field 'task' is not a string");
      r.task = task_from_string(task->get<std::string>());
    }
    r.partner = opt_int(j, "partner");
    r.stuck = opt_bool(j, "stuck");
    r.comm = opt_bool(j, "comm");
    r.version = opt_int(j, "version");
    if (const auto s = j.find("strategy"); s != j.end() && s->is_string()) r.strategy = s->get<std::string>();
    if (const auto a = j.find("assignment"); a != j.end() && !a->is_null()) {
      if (!a->is_array()) return unexpected("field 'assignment' is not an array");
      r.has_assignment = true;
      for (const auto& e : *a) {
        if (!e.is_object()) return unexpected("an 'assignment' entry is not an object");
        AssignmentEntry entry;
        const auto u = opt_int(e, "unum");
        if (!u) return unexpected("an 'assignment' entry has no 'unum'");
        entry.unum = *u;
        if (const auto task = e.find("task"); task != e.end() && task->is_string())
          entry.task = task_from_string(task->get<std::string>());
        entry.partner = opt_int(e, "partner");
        r.assignment.push_back(entry);
      }
    }
    if (const auto d = j.find("dead"); d != j.end() && d->is_array())
      for (const auto& u : *d)
        if (u.is_number_integer()) r.dead.push_back(u.get<int>());
    if (world) {
      if (const auto s = j.find("self"); s != j.end() && s->is_object())
        r.self = SelfEstimate{num(*s, "x", "self"), num(*s, "y", "self"), num(*s, "vx", "self"),
                              num(*s, "vy", "self"), num(*s, "body", "self")};
      if (const auto b = j.find("ball"); b != j.end() && b->is_object()) {
        BallEstimate be{
            num(*b, "x", "ball"), num(*b, "y", "ball"), num(*b, "vx", "ball"), num(*b, "vy", "ball"), 0, 0};
        be.age = opt_int(*b, "age").value_or(0);
        be.vel_age = opt_int(*b, "vel_age").value_or(be.age);
        r.ball = be;
      }
    }
  } catch (const std::exception& e) {
    return unexpected(e.what());
  }
  return r;
}

Expected<DecisionLog> read_decision_log(const std::string& path, const DecisionReadOptions& options) {
  DecisionLog log;
  log.path = path;
  log.team = detail::team_from_log_name(path, {".gz", ".jsonl"});
  const auto lines = detail::read_record_lines(
      path, log,
      [&](std::string_view line) -> std::optional<Expected<DecisionRecord>> {
        return parse_decision_line(line, options);
      },
      [](const DecisionRecord&) { return true; });
  if (!lines) return unexpected(lines.error());
  if (log.records.empty())
    return unexpected(
        "no decision records" +
            (lines->bad > 0 ? " (" + std::to_string(lines->bad) + " bad line(s))" : std::string()),
        path);
  log.build_index();
  return log;
}

}  // namespace unison::logstats
