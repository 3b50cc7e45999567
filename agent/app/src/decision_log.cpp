#include "unison/app/decision_log.hpp"

#include <filesystem>
#include <nlohmann/json.hpp>
#include <system_error>

namespace unison {
namespace {
double r3(double v) { return std::round(v * 1000.0) / 1000.0; }
const char* side_str(Side s) { return s == Side::Left ? "l" : s == Side::Right ? "r" : "?"; }
}  // namespace

Expected<DecisionLog> DecisionLog::open(const std::string& dir, const std::string& team, Unum unum) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) return unexpected("cannot create decision log folder: " + ec.message(), dir);
  const std::string path = (std::filesystem::path(dir) / (team + "-" + std::to_string(unum) + ".jsonl")).string();
  std::FILE* f = std::fopen(path.c_str(), "w");
  if (!f) return unexpected("cannot open for writing", path);
  // Unbuffered: the log buffers whole lines itself (pending_), so that a player killed at any
  // moment leaves a file of complete lines.
  std::setvbuf(f, nullptr, _IONBF, 0);
  return DecisionLog(f, path);
}

DecisionLog::DecisionLog(DecisionLog&& o) noexcept
    : file_(o.file_), path_(std::move(o.path_)), pending_(std::move(o.pending_)), records_(o.records_) {
  o.file_ = nullptr;
}
DecisionLog& DecisionLog::operator=(DecisionLog&& o) noexcept {
  if (this != &o) {
    flush();
    if (file_) std::fclose(file_);
    file_ = o.file_;
    path_ = std::move(o.path_);
    pending_ = std::move(o.pending_);
    records_ = o.records_;
    o.file_ = nullptr;
  }
  return *this;
}
DecisionLog::~DecisionLog() {
  flush();
  if (file_) std::fclose(file_);
}

std::string DecisionLog::record(const WorldModel& wm, const Decision& d, std::string_view commands) {
  using nlohmann::json;
  json j;
  j["t"] = wm.time();
  j["mode"] = std::string(to_string(wm.play_mode()));
  j["side"] = side_str(wm.side());
  j["unum"] = wm.unum();
  j["version"] = wm.config().protocol_version;
  const auto& s = wm.self();
  j["self"] = {{"x", r3(s.state.pos.x)},     {"y", r3(s.state.pos.y)},         {"vx", r3(s.state.vel.x)},
               {"vy", r3(s.state.vel.y)},    {"body", r3(s.state.body.deg())}, {"neck", r3(s.state.neck.deg())},
               {"stamina", r3(s.state.stamina)}, {"effort", r3(s.state.effort)}, {"sigma", r3(s.pos_sigma)},
               {"fix", s.last_fix}};
  const auto& b = wm.ball();
  if (b.known) {
    j["ball"] = {{"x", r3(b.state.pos.x)}, {"y", r3(b.state.pos.y)}, {"vx", r3(b.state.vel.x)},
                 {"vy", r3(b.state.vel.y)}, {"age", b.pos_age},       {"vel_age", b.vel_age},
                 {"sigma", r3(b.pos_sigma)}};
  } else {
    j["ball"] = nullptr;
  }
  json players = json::array();
  for (const auto& p : wm.players()) {
    json q = {{"side", side_str(p.side)}, {"goalie", p.goalie}, {"x", r3(p.pos.x)}, {"y", r3(p.pos.y)}, {"age", p.age}};
    q["unum"] = p.unum ? json(*p.unum) : json(nullptr);
    players.push_back(std::move(q));
  }
  j["players"] = std::move(players);
  j["strategy"] = d.strategy;
  j["comm"] = d.comm;
  j["action"] = d.action;
  j["task"] = d.task;
  j["partner"] = d.partner ? json(*d.partner) : json(nullptr);
  j["target"] = d.target ? json::array({r3(d.target->x), r3(d.target->y)}) : json(nullptr);
  j["receiver"] = d.receiver ? json(*d.receiver) : json(nullptr);
  const auto opt = [](const std::optional<int>& v) { return v ? json(*v) : json(nullptr); };
  j["reach"] = {{"me", opt(d.my_reach)}, {"mate", opt(d.mate_reach)}, {"opp", opt(d.opp_reach)}};
  if (d.assignment) {
    json a = json::array();
    for (const auto& e : *d.assignment) {
      json q = {{"unum", e.unum}, {"task", e.task}};
      q["partner"] = e.partner ? json(*e.partner) : json(nullptr);
      q["cost"] = e.cost ? json(r3(*e.cost)) : json(nullptr);
      q["target"] = e.target ? json::array({r3(e.target->x), r3(e.target->y)}) : json(nullptr);
      a.push_back(std::move(q));
    }
    j["assignment"] = std::move(a);
  } else {
    j["assignment"] = nullptr;
  }
  j["stuck"] = d.stuck;
  j["dead"] = d.dead;
  j["commands"] = std::string(commands);
  return j.dump();
}

void DecisionLog::flush() {
  if (file_ && !pending_.empty()) std::fwrite(pending_.data(), 1, pending_.size(), file_);
  pending_.clear();
}

void DecisionLog::write(const WorldModel& wm, const Decision& d, std::string_view commands) {
  if (!file_) return;
  pending_ += record(wm, d, commands);
  pending_ += '\n';
  ++records_;
  if (pending_.size() >= kFlushBytes) flush();
}

}  // namespace unison
