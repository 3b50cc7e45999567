#include "unison/logstats/events.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <tuple>

#include "unison/model/pitch.hpp"
#include "unison/protocol/monitor.hpp"

namespace unison::logstats {

namespace ps = protocol::player_state;

namespace {

constexpr double kShotMinSpeed = 1.2;  ///< [m/cycle]: slower kicks are dribbles/passes even towards the goal
constexpr double kGoalHalfWidth = 7.01;  ///< [m] rcssserver's default goal_width / 2

struct Bits {
  std::uint32_t any, fault;
};
Bits bits_of(TouchKind k) {
  switch (k) {
    case TouchKind::Kick: return {ps::kKick | ps::kKickFault, ps::kKickFault};
    case TouchKind::Tackle: return {ps::kTackle | ps::kTackleFault, ps::kTackleFault};
    case TouchKind::Catch: return {ps::kCatch | ps::kCatchFault, ps::kCatchFault};
  }
  return {0, 0};
}

/// rcssserver keeps the tackle and catch bits for several steps: only their first show counts. The
/// kick bits are cleared every step (a long kick aside), so consecutive kicks are all counted.
bool is_new(const GameLog& game, std::size_t k, int slot, TouchKind kind) {
  const auto b = bits_of(kind);
  const std::uint32_t now = game.frames[k].players[slot].state;
  if ((now & b.any) == 0) return false;
  if (kind == TouchKind::Kick) return (now & ps::kKick) != 0;
  return (game.frames[k - 1].players[slot].state & b.any) == 0;
}

Touch make_touch(const GameLog& game, std::size_t k, int slot, TouchKind kind) {
  const Frame& before = game.frames[k - 1];
  const Frame& after = game.frames[k];
  Touch t;
  t.kind = kind;
  t.player = player_of_slot(slot);
  t.success = (after.players[slot].state & bits_of(kind).fault) == 0;
  if (kind == TouchKind::Tackle) t.success = t.success && (after.players[slot].state & ps::kTackle) != 0;
  if (kind == TouchKind::Catch) t.success = t.success && (after.players[slot].state & ps::kCatch) != 0;
  t.frame = k;
  t.time = before.time;
  t.stime = before.stime;
  t.mode = before.mode;
  t.ball_x = before.ball.x;
  t.ball_y = before.ball.y;
  t.ball_vx = after.ball.vx;
  t.ball_vy = after.ball.vy;
  return t;
}

}  // namespace

std::vector<Touch> detect_touches(const GameLog& game, const TouchOptions& options) {
  std::vector<Touch> out;
  if (options.use_rcl && game.has_rcl()) {
    for (const auto& c : game.commands) {
      if (c.kind == CommandKind::Bye) continue;
      const std::size_t k = frame_after(game.frames, c.time, c.stime);
      if (k == 0 || k >= game.frames.size()) continue;
      const int slot = slot_of(c.player.side, c.player.unum);
      const TouchKind kind = c.kind == CommandKind::Kick     ? TouchKind::Kick
                             : c.kind == CommandKind::Tackle ? TouchKind::Tackle
                                                             : TouchKind::Catch;
      // A command the server did not execute (a second body command in the step, a tackle during
      // the tackle's own pause) leaves no new bit: it is not a touch attempt.
      if (!is_new(game, k, slot, kind)) continue;
      Touch t = make_touch(game, k, slot, kind);
      t.time = c.time;
      t.stime = c.stime;
      out.push_back(t);
    }
    // Touches of one step are simultaneous for rcssserver (every kick adds to the ball's
    // acceleration of that step); they are put in player order l1..l11, r1..r11, so that the rcl
    // and the state bits give the same sequence.
    std::sort(out.begin(), out.end(), [](const Touch& a, const Touch& b) {
      return std::tuple(a.frame, slot_of(a.player.side, a.player.unum), static_cast<int>(a.kind)) <
             std::tuple(b.frame, slot_of(b.player.side, b.player.unum), static_cast<int>(b.kind));
    });
    // The same command sent twice within one step is one attempt.
    out.erase(std::unique(out.begin(), out.end(),
                          [](const Touch& a, const Touch& b) {
                            return a.frame == b.frame && a.player == b.player && a.kind == b.kind;
                          }),
              out.end());
    return out;
  }
  for (std::size_t k = 1; k < game.frames.size(); ++k) {
    for (int slot = 0; slot < kSlots; ++slot) {
      for (TouchKind kind : {TouchKind::Kick, TouchKind::Tackle, TouchKind::Catch})
        if (is_new(game, k, slot, kind)) out.push_back(make_touch(game, k, slot, kind));
    }
  }
  return out;
}

std::string_view to_string(EventType t) {
  switch (t) {
    case EventType::Pass: return "Pass";
    case EventType::Dribble: return "Dribble";
    case EventType::MultiTouch: return "MultiTouch";
    case EventType::Interception: return "Interception";
    case EventType::Shoot: return "Shoot";
    case EventType::OutOfBounds: return "OutOfBounds";
  }
  return "?";
}

std::string_view to_string(Direction d) {
  switch (d) {
    case Direction::Front: return "front";
    case Direction::Back: return "back";
    case Direction::Left: return "left";
    case Direction::Right: return "right";
  }
  return "?";
}

Direction direction_of(Side side, double x1, double y1, double x2, double y2) {
  const double s = side == Side::Right ? -1.0 : 1.0;  // the right team attacks towards -x
  const double a = std::atan2(s * (y2 - y1), s * (x2 - x1)) * 180.0 / std::numbers::pi;
  if (std::abs(a) <= 45.0) return Direction::Front;
  if (std::abs(a) >= 135.0) return Direction::Back;
  // y points down: facing the attack direction, the left hand is towards -y.
  return a < 0 ? Direction::Left : Direction::Right;
}

bool is_shot(Side attacker, double x, double y, double vx, double vy, double ball_decay) {
  const double s = attacker == Side::Right ? -1.0 : 1.0;
  // In the attacker's frame the goal is at +52.5.
  const double ax = s * x, ay = s * y, avx = s * vx, avy = s * vy;
  if (avx <= 0.0 || std::hypot(avx, avy) < kShotMinSpeed) return false;
  const double gx = Pitch::kHalfLength;
  if (std::hypot(gx - ax, ay) > kShotMaxDist) return false;
  // Ball travel under the decay: v / (1 - decay) along the kick direction in the limit.
  const double reach_x = avx / (1.0 - ball_decay);
  if (reach_x < gx - ax) return false;
  const double y_at_line = ay + avy * (gx - ax) / avx;
  return std::abs(y_at_line) <= kGoalHalfWidth + kShotMouthMargin;
}

std::vector<Event> extract_events(const GameLog& game, const std::vector<Touch>& all) {
  std::vector<Touch> touches;
  for (const auto& t : all)
    if (t.success) touches.push_back(t);
  // Steps in which both teams touched the ball: nobody owns the ball there.
  std::vector<std::uint8_t> sides(game.frames.size(), 0);
  for (const auto& t : touches) sides[t.frame] |= t.player.side == Side::Left ? 1 : 2;
  auto contested = [&](std::size_t frame) { return sides[frame] == 3; };
  std::vector<Event> out;
  auto begin_event = [&](EventType type, const Touch& a) {
    Event e;
    e.type = type;
    e.from = a.player;
    e.time1 = a.time;
    e.mode1 = a.mode;
    e.x1 = a.ball_x;
    e.y1 = a.ball_y;
    return e;
  };
  for (std::size_t i = 0; i < touches.size(); ++i) {
    const Touch& a = touches[i];
    if (contested(a.frame)) continue;
    const bool shot = a.kind != TouchKind::Catch && is_shot(a.player.side, a.ball_x, a.ball_y, a.ball_vx,
                                                            a.ball_vy, game.server.ball_decay);
    const std::size_t end = i + 1 < touches.size() ? touches[i + 1].frame : game.frames.size();
    // Did the play stop between A's touch and B's step? Frames a.frame .. end-1: the last of them
    // is the show B's command was answered from, so a B that restarts play (a set piece) sees it.
    // A set piece that stays in force after its kick (a goal kick until the ball leaves the
    // penalty area) is not a stop.
    std::size_t first = a.frame;
    while (first < end && a.mode != PlayMode::PlayOn && game.frames[first].mode == a.mode) ++first;
    std::size_t stop = end;
    for (std::size_t k = first; k < end; ++k) {
      if (game.frames[k].mode != PlayMode::PlayOn) {
        stop = k;
        break;
      }
    }
    if (stop == end && i + 1 >= touches.size()) continue;  // the log ends during play
    if (stop < end) {
      const Frame& f = game.frames[stop];
      const bool goal_for_a = (f.mode == PlayMode::AfterGoalLeft && a.player.side == Side::Left) ||
                              (f.mode == PlayMode::AfterGoalRight && a.player.side == Side::Right);
      const bool out_of_bounds = f.mode == PlayMode::KickInLeft || f.mode == PlayMode::KickInRight ||
                                 f.mode == PlayMode::CornerKickLeft || f.mode == PlayMode::CornerKickRight ||
                                 f.mode == PlayMode::GoalKickLeft || f.mode == PlayMode::GoalKickRight;
      auto end_neutral = [&](Event e, bool success) {
        e.to = {Side::Neutral, -1};
        e.time2 = f.time;
        e.x2 = f.ball.x;
        e.y2 = f.ball.y;
        e.success = success;
        e.direction = direction_of(a.player.side, e.x1, e.y1, e.x2, e.y2);
        out.push_back(e);
      };
      const bool goal_against_a = (f.mode == PlayMode::AfterGoalLeft && a.player.side == Side::Right) ||
                                  (f.mode == PlayMode::AfterGoalRight && a.player.side == Side::Left);
      if (goal_for_a) {
        end_neutral(begin_event(EventType::Shoot, a), true);
      } else if (goal_against_a) {
        // A defender or the goalie touched a shot that still went in: the shot scored.
        for (auto it = out.rbegin(); it != out.rend(); ++it) {
          if (it->time2 < a.time) break;
          if (it->type == EventType::Shoot && it->to == a.player && it->time2 == a.time) {
            it->success = true;
            break;
          }
        }
      } else {
        if (shot) end_neutral(begin_event(EventType::Shoot, a), false);
        if (out_of_bounds) end_neutral(begin_event(EventType::OutOfBounds, a), false);
        const bool offside = (f.mode == PlayMode::OffsideLeft && a.player.side == Side::Left) ||
                             (f.mode == PlayMode::OffsideRight && a.player.side == Side::Right);
        if (offside && !shot)
          end_neutral(begin_event(EventType::Pass, a), false);  // pass to an offside player
      }
      continue;
    }
    const Touch& b = touches[i + 1];
    // Touches in the same step are simultaneous: A's ball is B's ball, the chain goes on from B.
    if (b.frame == a.frame) continue;
    auto end_at = [&](Event e, const Touch& t, bool success) {
      e.to = t.player;
      e.time2 = t.time;
      e.x2 = t.ball_x;
      e.y2 = t.ball_y;
      e.success = success;
      e.direction = direction_of(a.player.side, e.x1, e.y1, e.x2, e.y2);
      out.push_back(e);
    };
    if (shot && !(b.player == a.player)) {
      end_at(begin_event(EventType::Shoot, a), b, false);  // saved, blocked or deflected
      continue;
    }
    if (contested(b.frame)) continue;  // both teams met the ball: neither a pass nor a loss
    if (b.player == a.player) {
      const double d = std::hypot(b.ball_x - a.ball_x, b.ball_y - a.ball_y);
      end_at(begin_event(d >= kDribbleMinDist ? EventType::Dribble : EventType::MultiTouch, a), b, true);
    } else if (b.player.side == a.player.side) {
      end_at(begin_event(EventType::Pass, a), b, true);
    } else {
      end_at(begin_event(EventType::Pass, a), b, false);
      Event e;
      e.type = EventType::Interception;
      e.from = b.player;
      e.time1 = b.time;
      e.mode1 = b.mode;
      e.x1 = b.ball_x;
      e.y1 = b.ball_y;
      e.to = a.player;
      e.time2 = a.time;
      e.x2 = a.ball_x;
      e.y2 = a.ball_y;
      e.success = true;
      out.push_back(e);
    }
  }
  return out;
}

}  // namespace unison::logstats
