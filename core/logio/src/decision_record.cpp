#include "unison/logio/decision_record.hpp"

#include <cstdint>
#include <stdexcept>
#include <utility>

#include <nlohmann/json.hpp>

#include "unison/logio/json_line.hpp"

namespace unison::logio {
namespace {

JsonLine::Milli r3(double v) { return {v}; }  // 3 decimals (JsonLine::value(Milli))
const char* side_str(Side s) { return s == Side::Left ? "l" : s == Side::Right ? "r" : "?"; }

void write_xy(JsonLine& j, const char* name, const std::optional<Vec2>& v) {
  j.key(name);
  if (!v) {
    j.null();
    return;
  }
  j.begin_array().value(r3(v->x)).value(r3(v->y)).end_array();
}

/// No task is "" (the schema's `task` is a string; unison-wmreplay's records have no decision).
void write_task(JsonLine& j, const std::optional<Task>& t) {
  j.field("task", t ? task_name(*t) : std::string_view());
}

}  // namespace

void append_json_line(std::string& out, const DecisionRecord& r) {
  JsonLine j(out);
  j.begin_object();
  j.field("t", r.t);
  j.field("mode", r.mode ? std::optional<std::string_view>(to_string(*r.mode)) : std::nullopt);
  j.field("side", side_str(r.side)).field("unum", r.unum).field("version", r.version);
  j.key("self");
  if (const auto& s = r.self) {
    j.begin_object();
    j.field("x", r3(s->x)).field("y", r3(s->y)).field("vx", r3(s->vx)).field("vy", r3(s->vy));
    j.field("body", r3(s->body)).field("neck", r3(s->neck));
    j.field("stamina", r3(s->stamina)).field("effort", r3(s->effort));
    j.field("sigma", r3(s->sigma)).field("fix", s->fix);
    j.end_object();
  } else {
    j.null();
  }
  j.key("ball");
  if (const auto& b = r.ball) {
    j.begin_object();
    j.field("x", r3(b->x)).field("y", r3(b->y)).field("vx", r3(b->vx)).field("vy", r3(b->vy));
    j.field("age", b->age).field("vel_age", b->vel_age).field("sigma", r3(b->sigma));
    j.field("vsigma", r3(b->vsigma)).field("heard_age", b->heard_age).field("from_heard", b->from_heard);
    j.end_object();
  } else {
    j.null();
  }
  j.key("players").begin_array();
  for (const auto& p : r.players) {
    j.begin_object();
    j.field("side", side_str(p.side)).field("goalie", p.goalie);
    j.field("x", r3(p.x)).field("y", r3(p.y)).field("age", p.age);
    j.field("unum", p.unum);
    j.end_object();
  }
  j.end_array();
  j.field("strategy", r.strategy).field("comm", r.comm).field("action", r.action);
  write_task(j, r.task);
  j.field("partner", r.partner);
  write_xy(j, "target", r.target);
  j.field("receiver", r.receiver);
  j.key("reach").begin_object();
  j.field("me", r.reach.me).field("mate", r.reach.mate).field("opp", r.reach.opp);
  j.end_object();
  j.key("assignment");
  if (r.assignment) {
    j.begin_array();
    for (const auto& e : *r.assignment) {
      j.begin_object();
      j.field("unum", e.unum);
      write_task(j, e.task);
      j.field("partner", e.partner);
      j.field("cost", e.cost ? std::optional<JsonLine::Milli>(r3(*e.cost)) : std::nullopt);
      write_xy(j, "target", e.target);
      j.end_object();
    }
    j.end_array();
  } else {
    j.null();
  }
  if (r.assignment) j.field("rule", r.rule);
  j.field("stuck", r.stuck);
  j.key("dead").begin_array();
  for (const Unum u : r.dead) j.value(u);
  j.end_array();
  j.field("commands", r.commands);
  j.end_object();
}

std::string to_json_line(const DecisionRecord& r) {
  std::string out;
  out.reserve(2048);
  append_json_line(out, r);
  return out;
}

// ------------------------------------------------------------------ reading

namespace {

using nlohmann::json;

/// A field of the wrong type: thrown inside the parse, returned as its error.
[[noreturn]] void bad_field(const std::string& what) { throw std::runtime_error(what); }

std::optional<int> opt_int(const json& j, const char* key) {
  const auto it = j.find(key);
  if (it == j.end() || it->is_null()) return std::nullopt;
  if (!it->is_number_integer()) bad_field(std::string("field '") + key + "' is not an integer");
  return it->get<int>();
}
std::optional<bool> opt_bool(const json& j, const char* key) {
  const auto it = j.find(key);
  if (it == j.end() || it->is_null()) return std::nullopt;
  if (!it->is_boolean()) bad_field(std::string("field '") + key + "' is not a boolean");
  return it->get<bool>();
}
std::optional<double> opt_num(const json& j, const char* key) {
  const auto it = j.find(key);
  if (it == j.end() || it->is_null()) return std::nullopt;
  if (!it->is_number()) bad_field(std::string("field '") + key + "' is not a number");
  return it->get<double>();
}
/// A required number of an object `parent` ("self.x").
double num(const json& j, const char* key, const char* parent) {
  const auto it = j.find(key);
  if (it == j.end() || !it->is_number())
    bad_field(std::string("field '") + parent + "." + key + "' is missing or not a number");
  return it->get<double>();
}
std::string opt_string(const json& j, const char* key) {
  const auto it = j.find(key);
  return it != j.end() && it->is_string() ? it->get<std::string>() : std::string();
}
std::optional<Vec2> opt_xy(const json& j, const char* key) {
  const auto it = j.find(key);
  if (it == j.end() || it->is_null()) return std::nullopt;
  if (!it->is_array() || it->size() != 2 || !(*it)[0].is_number() || !(*it)[1].is_number())
    bad_field(std::string("field '") + key + "' is not [x, y]");
  return Vec2{(*it)[0].get<double>(), (*it)[1].get<double>()};
}
/// A task name; a name this reader does not know (a newer player's) reads as no task.
std::optional<Task> opt_task(const json& t) {
  if (!t.is_string()) return std::nullopt;
  const auto task = parse_task(t.get_ref<const std::string&>());
  return task ? std::optional<Task>(*task) : std::nullopt;
}

/// The fields no statistics reads (`players` is most of a line's bytes): dropped while parsing
/// unless DecisionReadOptions::details.
bool detail_key(const json& key) {
  return key == "players" || key == "commands" || key == "reach" || key == "target";
}

/// The required position and velocity [m, m/cycle] of object `parent` ("self", "ball").
template <class Record>
void read_motion(const json& j, const char* parent, Record& r) {
  r.x = num(j, "x", parent);
  r.y = num(j, "y", parent);
  r.vx = num(j, "vx", parent);
  r.vy = num(j, "vy", parent);
}

SelfRecord read_self(const json& s) {
  SelfRecord r;
  read_motion(s, "self", r);
  r.body = num(s, "body", "self");
  r.neck = opt_num(s, "neck").value_or(0.0);
  r.stamina = opt_num(s, "stamina").value_or(0.0);
  r.effort = opt_num(s, "effort").value_or(0.0);
  r.sigma = opt_num(s, "sigma").value_or(0.0);
  r.fix = opt_int(s, "fix").value_or(0);
  return r;
}

BallRecord read_ball(const json& b) {
  BallRecord r;
  read_motion(b, "ball", r);
  r.age = opt_int(b, "age").value_or(0);
  r.vel_age = opt_int(b, "vel_age").value_or(r.age);
  r.sigma = opt_num(b, "sigma").value_or(0.0);
  r.vsigma = opt_num(b, "vsigma").value_or(0.0);
  r.heard_age = opt_int(b, "heard_age").value_or(0);
  r.from_heard = opt_bool(b, "from_heard").value_or(false);
  return r;
}

PlayerRecord read_player(const json& p) {
  if (!p.is_object()) bad_field("a 'players' entry is not an object");
  PlayerRecord r;
  const std::string side = opt_string(p, "side");
  r.side = side == "l" ? Side::Left : side == "r" ? Side::Right : Side::Neutral;
  r.goalie = opt_bool(p, "goalie").value_or(false);
  r.x = num(p, "x", "players");
  r.y = num(p, "y", "players");
  r.age = opt_int(p, "age").value_or(0);
  r.unum = opt_int(p, "unum");
  return r;
}

Expected<AssignmentRecord> read_assignment_entry(const json& e) {
  if (!e.is_object()) return unexpected("an 'assignment' entry is not an object");
  AssignmentRecord r;
  const auto u = opt_int(e, "unum");
  if (!u) return unexpected("an 'assignment' entry has no 'unum'");
  r.unum = *u;
  if (const auto task = e.find("task"); task != e.end()) r.task = opt_task(*task);
  r.partner = opt_int(e, "partner");
  r.cost = opt_num(e, "cost");
  r.target = opt_xy(e, "target");
  return r;
}

Expected<DecisionRecord> read_record(const json& j, const DecisionReadOptions& options) {
  DecisionRecord r;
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
  if (unum == j.end() || !unum->is_number_integer() || unum->get<int>() < 1 || unum->get<int>() > kMaxPlayers)
    return unexpected("field 'unum' must be an integer 1..11");
  r.unum = unum->get<Unum>();
  if (const auto m = j.find("mode"); m != j.end() && m->is_string())
    r.mode = play_mode_from_string(m->get_ref<const std::string&>());
  if (const auto task = j.find("task"); task != j.end() && !task->is_null()) {
    if (!task->is_string()) return unexpected("field 'task' is not a string");
    r.task = opt_task(*task);
  }
  r.partner = opt_int(j, "partner");
  r.stuck = opt_bool(j, "stuck");
  r.comm = opt_bool(j, "comm");
  r.version = opt_int(j, "version");
  r.strategy = opt_string(j, "strategy");
  r.action = opt_string(j, "action");
  r.receiver = opt_int(j, "receiver");
  r.rule = opt_string(j, "rule");
  if (const auto a = j.find("assignment"); a != j.end() && !a->is_null()) {
    if (!a->is_array()) return unexpected("field 'assignment' is not an array");
    r.assignment.emplace();
    for (const auto& e : *a) {
      auto entry = read_assignment_entry(e);
      if (!entry) return unexpected(entry.error());
      r.assignment->push_back(*entry);
    }
  }
  if (const auto d = j.find("dead"); d != j.end() && d->is_array())
    for (const auto& u : *d)
      if (u.is_number_integer()) r.dead.push_back(u.get<Unum>());
  if (options.world) {
    if (const auto s = j.find("self"); s != j.end() && s->is_object()) r.self = read_self(*s);
    if (const auto b = j.find("ball"); b != j.end() && b->is_object()) r.ball = read_ball(*b);
  }
  if (options.details) {
    if (const auto p = j.find("players"); p != j.end() && p->is_array())
      for (const auto& e : *p) r.players.push_back(read_player(e));
    r.target = opt_xy(j, "target");
    if (const auto reach = j.find("reach"); reach != j.end() && reach->is_object())
      r.reach = {opt_int(*reach, "me"), opt_int(*reach, "mate"), opt_int(*reach, "opp")};
    r.commands = opt_string(j, "commands");
  }
  return r;
}

}  // namespace

Expected<DecisionRecord> parse_decision_record(std::string_view line, const DecisionReadOptions& options) {
  json j;
  try {
    j = json::parse(line.begin(), line.end(), [&options](int depth, json::parse_event_t event, json& parsed) {
      if (depth == 1 && event == json::parse_event_t::key) {
        if (!options.details && detail_key(parsed)) return false;
        if (!options.world && (parsed == "self" || parsed == "ball")) return false;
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
  try {
    return read_record(j, options);
  } catch (const std::exception& e) {
    return unexpected(e.what());
  }
}

// ------------------------------------------------------------------ the file

Expected<DecisionLogWriter> DecisionLogWriter::open(const std::string& path, Compression compression) {
  auto file = TextWriter::open(path, compression);
  if (!file) return unexpected(file.error());
  return DecisionLogWriter(std::move(*file));
}

DecisionLogWriter& DecisionLogWriter::operator=(DecisionLogWriter&& o) noexcept {
  if (this != &o) {
    flush();
    file_ = std::move(o.file_);
    pending_ = std::exchange(o.pending_, {});
    records_ = o.records_;
  }
  return *this;
}

DecisionLogWriter::~DecisionLogWriter() { flush(); }

void DecisionLogWriter::write(const DecisionRecord& r) {
  if (!file_.is_open()) return;
  append_json_line(pending_, r);
  pending_ += '\n';
  ++records_;
  if (pending_.size() >= kFlushBytes) flush();
}

void DecisionLogWriter::flush() {
  // A failed write cannot be helped inside the player's cycle: the log is best effort.
  if (file_.is_open() && !pending_.empty()) {
    (void)file_.write(pending_);
    (void)file_.flush();
  }
  pending_.clear();
}

}  // namespace unison::logio
