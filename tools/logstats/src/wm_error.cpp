#include "unison/logstats/wm_error.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <ostream>
#include <tuple>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "unison/logstats/events.hpp"

namespace unison::logstats {

ErrorSummary summarize_errors(std::vector<double>& values) {
  ErrorSummary s;
  s.n = values.size();
  if (values.empty()) return s;
  std::sort(values.begin(), values.end());
  double sum = 0;
  for (double v : values) sum += v;
  s.mean = sum / static_cast<double>(s.n);
  // Nearest rank: the smallest value with at least 95% of the sample at or below it.
  const auto rank = static_cast<std::size_t>(std::ceil(0.95 * static_cast<double>(s.n)));
  s.p95 = values[std::max<std::size_t>(rank, 1) - 1];
  s.max = values.back();
  return s;
}

namespace {
struct Samples {
  std::size_t records = 0, no_vel = 0, floor_records = 0;
  double floor_sum = 0;
  std::vector<double> self_pos, body, ball_pos, ball_vel, ball_vel_near;
};
double angle_diff_deg(double a, double b) {
  double d = std::fmod(a - b, 360.0);
  if (d < -180.0) d += 360.0;
  if (d > 180.0) d -= 360.0;
  return std::abs(d);
}
}  // namespace

std::vector<WmErrorGroup> world_model_error(const GameLog& game, const std::vector<DecisionLog>& logs) {
  // time -> frame index, only for times with exactly one show that is play_on.
  std::map<Cycle, std::size_t> single;
  for (std::size_t i = 0; i < game.frames.size(); ++i) {
    const Frame& f = game.frames[i];
    const bool alone = (i == 0 || game.frames[i - 1].time != f.time) &&
                       (i + 1 == game.frames.size() || game.frames[i + 1].time != f.time);
    if (alone && f.mode == PlayMode::PlayOn) single.emplace(f.time, i);
  }
  // The see reports the ball's velocity within the player type's ball_vel_far_length.
  const auto far_length = [&](const PlayerFrame& p) {
    return p.type < game.player_types.size() ? game.player_types[p.type].ball_vel_far_length
                                             : PlayerType{}.ball_vel_far_length;
  };
  // The players whose touch of the ball ended the step to each show.
  std::vector<std::vector<int>> touchers(game.frames.size());
  for (const Touch& t : detect_touches(game))
    if (t.success && t.frame < touchers.size())
      touchers[t.frame].push_back(slot_of(t.player.side, t.player.unum));
  // The floor of one record's ball-velocity error (wm_error.hpp): a touch in the step to frame i
  // that no say heard now can carry, seen by this far player only as a position.
  const auto vel_floor = [&](std::size_t i, Side side, const PlayerFrame& p, double dist) {
    if (i == 0 || game.frames[i - 1].time != game.frames[i].time - 1) return 0.0;
    const bool unknowable = std::any_of(touchers[i].begin(), touchers[i].end(), [&](int slot) {
      const PlayerFrame& q = game.frames[i].players[static_cast<std::size_t>(slot)];
      return player_of_slot(slot).side != side ||
             std::hypot(q.x - p.x, q.y - p.y) > game.server.audio_cut_dist;
    });
    if (!unknowable) return 0.0;
    const BallFrame &b = game.frames[i].ball, &prev = game.frames[i - 1].ball;
    const double decay = game.server.ball_decay;
    const double missed = std::hypot(b.vx - decay * prev.vx, b.vy - decay * prev.vy);
    // The distance is log-quantised with quantize_step q: off by U(-q/2, q/2) of it, q/4 on average.
    return std::min(missed, decay * game.server.quantize_step / 4.0 * dist);
  };
  // (0 left / 1 right, version, source)
  std::map<std::tuple<int, std::string, DecisionSource>, Samples> groups;
  for (const DecisionLog& log : logs) {
    const int slot = slot_of(log.side, log.unum);
    for (const DecisionRecord& r : log.records) {
      if (r.mode && *r.mode != PlayMode::PlayOn) continue;
      if (r.stopped && *r.stopped > 0) continue;  // librcsc: a stoppage (the clock stands still)
      const auto it = single.find(r.t);
      if (it == single.end()) continue;
      const Frame& f = game.frames[it->second];
      const PlayerFrame& p = f.players[static_cast<std::size_t>(slot)];
      if (p.state == 0) continue;
      Samples& s = groups[{log.side == Side::Right ? 1 : 0,
                           r.version ? std::to_string(*r.version) : "unknown", log.source}];
      ++s.records;
      if (r.self) {
        s.self_pos.push_back(std::hypot(r.self->x - p.x, r.self->y - p.y));
        s.body.push_back(angle_diff_deg(r.self->body, p.body));
      }
      if (r.ball && r.ball->age <= kBallSeenMaxAge) {
        s.ball_pos.push_back(std::hypot(r.ball->x - f.ball.x, r.ball->y - f.ball.y));
        if (r.ball_vel_known) {
          const double e = std::hypot(r.ball->vx - f.ball.vx, r.ball->vy - f.ball.vy);
          s.ball_vel.push_back(e);
          const double dist = std::hypot(p.x - f.ball.x, p.y - f.ball.y);
          if (dist <= far_length(p)) {
            s.ball_vel_near.push_back(e);
          } else if (const double fl = vel_floor(it->second, log.side, p, dist); fl > 0.0) {
            s.floor_sum += fl;
            ++s.floor_records;
          }
        } else {
          ++s.no_vel;
        }
      }
    }
  }
  std::vector<WmErrorGroup> out;
  for (auto& [key, s] : groups) {
    WmErrorGroup g;
    g.side = std::get<0>(key) == 0 ? Side::Left : Side::Right;
    g.team = game.team_name(g.side);
    g.version = std::get<1>(key);
    g.source = std::get<2>(key);
    g.ball_seen_no_vel = s.no_vel;
    g.records = s.records;
    g.self_pos = summarize_errors(s.self_pos);
    g.body = summarize_errors(s.body);
    g.ball_pos = summarize_errors(s.ball_pos);
    g.ball_vel = summarize_errors(s.ball_vel);
    g.ball_vel_near = summarize_errors(s.ball_vel_near);
    g.ball_vel_floor = s.ball_vel.empty() ? 0.0 : s.floor_sum / static_cast<double>(s.ball_vel.size());
    g.ball_vel_floor_records = s.floor_records;
    out.push_back(std::move(g));
  }
  return out;
}

nlohmann::json to_json(const std::vector<WmErrorGroup>& groups) {
  auto e = [](const ErrorSummary& s) {
    return nlohmann::json{{"n", s.n}, {"mean", s.mean}, {"p95", s.p95}, {"max", s.max}};
  };
  nlohmann::json out = nlohmann::json::array();
  for (const auto& g : groups)
    out.push_back(
        {{"team", g.team},
         {"side", std::string(1, side_char(g.side))},
         {"version", g.version},
         {"records", g.records},
         {"self_pos_m", e(g.self_pos)},
         {"body_deg", e(g.body)},
         {"ball_pos_m", e(g.ball_pos)},
         {"ball_vel_m_per_cycle", e(g.ball_vel)},
         {"ball_vel_near_m_per_cycle", e(g.ball_vel_near)},
         {"ball_vel_floor_m_per_cycle", {{"mean", g.ball_vel_floor}, {"records", g.ball_vel_floor_records}}},
         {"ball_seen_no_vel", g.ball_seen_no_vel},
         {"source", g.source == DecisionSource::LibrcscDebugLog ? "librcsc_debug_log" : "decision_log"}});
  return out;
}

void write_wm_report(std::ostream& out, const std::vector<WmErrorGroup>& groups) {
  out << "world-model error (decision logs vs rcg, play_on; ball when seen in the last 3 cycles)\n";
  if (groups.empty()) {
    out << "  no decision records matched a play_on show\n";
    return;
  }
  out << fmt::format("  {:<16} {:>7} {:>8}  {:>19}  {:>19}  {:>19}  {:>19}  {:>19}  {:>9}\n", "team",
                     "version", "records", "self pos m mean/p95", "body deg mean/p95", "ball pos m mean/p95",
                     "ball vel mean/p95", "vel near mean/p95", "vel floor");
  auto c = [](const ErrorSummary& s) {
    return s.n == 0 ? std::string("-") : fmt::format("{:.3f}/{:.3f}", s.mean, s.p95);
  };
  for (const auto& g : groups) {
    std::string note;
    if (g.source == DecisionSource::LibrcscDebugLog) note = "librcsc debug log";
    if (g.ball_seen_no_vel > 0)
      note +=
          (note.empty() ? "" : "; ") + fmt::format("{} ball records without velocity", g.ball_seen_no_vel);
    out << fmt::format("  {:<16} {:>7} {:>8}  {:>19}  {:>19}  {:>19}  {:>19}  {:>19}  {:>9}{}\n",
                       g.team + " (" + side_char(g.side) + ")", g.version, g.records, c(g.self_pos),
                       c(g.body), c(g.ball_pos), c(g.ball_vel), c(g.ball_vel_near),
                       g.ball_vel.n == 0 ? std::string("-") : fmt::format("{:.3f}", g.ball_vel_floor),
                       note.empty() ? "" : "  (" + note + ")");
  }
}

}  // namespace unison::logstats
