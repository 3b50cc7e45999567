#include "unison/app/decision_log.hpp"

#include "unison/app/json_line.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <system_error>

namespace unison {
namespace {
JsonLine::Milli r3(double v) { return {v}; }  // 3 decimals (JsonLine::value(Milli))
const char* side_str(Side s) { return s == Side::Left ? "l" : s == Side::Right ? "r" : "?"; }
}  // namespace

Expected<DecisionLog> DecisionLog::open(const std::string& dir, const std::string& team, Unum unum) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) return unexpected("cannot create decision log folder: " + ec.message(), dir);
  const std::string path =
      (std::filesystem::path(dir) / (team + "-" + std::to_string(unum) + ".jsonl")).string();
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
  std::string out;
  out.reserve(2048);
  append_record(out, wm, d, commands);
  return out;
}

void DecisionLog::append_record(std::string& out, const WorldModel& wm, const Decision& d,
                                std::string_view commands) {
  JsonLine j(out);
  const auto xy = [&j](const char* name, const std::optional<Vec2>& v) {
    j.key(name);
    if (!v) {
      j.null();
      return;
    }
    j.begin_array().value(r3(v->x)).value(r3(v->y)).end_array();
  };
  j.begin_object();
  j.field("t", wm.time()).field("mode", to_string(wm.play_mode())).field("side", side_str(wm.side()));
  j.field("unum", wm.unum()).field("version", wm.config().protocol_version);
  const auto& s = wm.self();
  j.key("self").begin_object();
  j.field("x", r3(s.state.pos.x)).field("y", r3(s.state.pos.y));
  j.field("vx", r3(s.state.vel.x)).field("vy", r3(s.state.vel.y));
  j.field("body", r3(s.state.body.deg())).field("neck", r3(s.state.neck.deg()));
  j.field("stamina", r3(s.state.stamina)).field("effort", r3(s.state.effort));
  j.field("sigma", r3(s.pos_sigma)).field("fix", s.last_fix);
  j.end_object();
  const auto& b = wm.ball();
  j.key("ball");
  if (b.known) {
    j.begin_object();
    j.field("x", r3(b.state.pos.x)).field("y", r3(b.state.pos.y));
    j.field("vx", r3(b.state.vel.x)).field("vy", r3(b.state.vel.y));
    j.field("age", b.pos_age).field("vel_age", b.vel_age).field("sigma", r3(b.pos_sigma));
    j.field("vsigma", r3(b.vel_sigma))
        .field("heard_age", std::min(b.heard_age, 1000))
        .field("from_heard", b.from_heard);
    j.end_object();
  } else {
    j.null();
  }
  j.key("players").begin_array();
  for (const auto& p : wm.players()) {
    j.begin_object();
    j.field("side", side_str(p.side)).field("goalie", p.goalie);
    j.field("x", r3(p.pos.x)).field("y", r3(p.pos.y)).field("age", p.age);
    j.key("unum").value(p.unum);
    j.end_object();
  }
  j.end_array();
  j.field("strategy", d.strategy ? strategy_name(*d.strategy) : std::string_view{}).field("comm", d.comm);
  j.field("action", action_name(d.action))
      .field("task", d.task ? coordination::task_name(*d.task) : std::string_view{});
  j.field("partner", d.partner);
  xy("target", d.target);
  j.field("receiver", d.receiver);
  j.key("reach").begin_object();
  j.field("me", d.my_reach).field("mate", d.mate_reach).field("opp", d.opp_reach);
  j.end_object();
  j.key("assignment");
  if (d.assignment) {
    j.begin_array();
    for (const auto& e : *d.assignment) {
      j.begin_object();
      j.field("unum", e.unum).field("task", coordination::task_name(e.task)).field("partner", e.partner);
      j.key("cost");
      if (e.cost)
        j.value(r3(*e.cost));
      else
        j.null();
      xy("target", e.target);
      j.end_object();
    }
    j.end_array();
  } else {
    j.null();
  }
  if (d.assignment) j.field("rule", d.rule);
  j.field("stuck", d.stuck);
  j.key("dead").begin_array();
  for (const Unum u : d.dead) j.value(u);
  j.end_array();
  j.field("commands", commands);
  j.end_object();
}

void DecisionLog::flush() {
  if (file_ && !pending_.empty()) std::fwrite(pending_.data(), 1, pending_.size(), file_);
  pending_.clear();
}

void DecisionLog::write(const WorldModel& wm, const Decision& d, std::string_view commands) {
  if (!file_) return;
  append_record(pending_, wm, d, commands);
  pending_ += '\n';
  ++records_;
  if (pending_.size() >= kFlushBytes) flush();
}

}  // namespace unison
