#include "unison/app/decision_log.hpp"

#include <algorithm>
#include <filesystem>
#include <system_error>

namespace unison {

Expected<DecisionLog> DecisionLog::open(const std::string& dir, const std::string& team, Unum unum) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) return unexpected("cannot create decision log folder: " + ec.message(), dir);
  const std::string path =
      (std::filesystem::path(dir) / (team + "-" + std::to_string(unum) + ".jsonl")).string();
  auto writer = logio::DecisionLogWriter::open(path);
  if (!writer) return unexpected(writer.error());
  return DecisionLog(std::move(*writer));
}

void DecisionLog::fill_record(logio::DecisionRecord& r, const WorldModel& wm, const Decision& d,
                              std::string_view commands) {
  r.t = wm.time();
  r.mode = wm.play_mode();
  r.side = wm.side();
  r.unum = wm.unum();
  r.version = wm.config().protocol_version;
  const auto& s = wm.self();
  r.self = logio::SelfRecord{s.state.pos.x,      s.state.pos.y,      s.state.vel.x,   s.state.vel.y,
                             s.state.body.deg(), s.state.neck.deg(), s.state.stamina, s.state.effort,
                             s.pos_sigma,        s.last_fix};
  const auto& b = wm.ball();
  if (b.known)
    r.ball = logio::BallRecord{b.state.pos.x, b.state.pos.y, b.state.vel.x,
                               b.state.vel.y, b.pos_age,     b.vel_age,
                               b.pos_sigma,   b.vel_sigma,   std::min(b.heard_age, 1000),
                               b.from_heard};
  else
    r.ball.reset();
  r.players.clear();
  for (const auto& p : wm.players()) r.players.push_back({p.side, p.goalie, p.pos.x, p.pos.y, p.age, p.unum});
  r.strategy = d.strategy ? std::string(strategy_name(*d.strategy)) : std::string();
  r.comm = d.comm;
  r.action = action_name(d.action);
  r.task = d.task;
  r.partner = d.partner;
  r.target = d.target;
  r.receiver = d.receiver;
  r.reach = {d.my_reach, d.mate_reach, d.opp_reach};
  if (d.assignment) {
    if (!r.assignment) r.assignment.emplace();
    r.assignment->clear();
    for (const auto& e : *d.assignment)
      r.assignment->push_back({e.unum, e.task, e.partner, e.cost, e.target});
  } else {
    r.assignment.reset();
  }
  r.rule = d.rule;
  r.stuck = d.stuck;
  r.dead = d.dead;
  r.commands = commands;
}

std::string DecisionLog::record(const WorldModel& wm, const Decision& d, std::string_view commands) {
  logio::DecisionRecord r;
  fill_record(r, wm, d, commands);
  return logio::to_json_line(r);
}

void DecisionLog::write(const WorldModel& wm, const Decision& d, std::string_view commands) {
  fill_record(scratch_, wm, d, commands);
  writer_.write(scratch_);
}

}  // namespace unison
