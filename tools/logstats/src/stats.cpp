#include "unison/logstats/stats.hpp"

#include "unison/model/pitch.hpp"
#include "unison/protocol/monitor.hpp"

namespace unison::logstats {

namespace ps = protocol::player_state;

namespace {
int idx(Side s) { return s == Side::Right ? 1 : 0; }
}  // namespace

std::vector<Side> dominance(const GameLog& game, const std::vector<Touch>& touches) {
  std::vector<Side> out(game.frames.size(), Side::Neutral);
  Side dom = Side::Neutral;
  std::size_t ti = 0;
  for (std::size_t k = 0; k < game.frames.size(); ++k) {
    if (k > 0 && game.frames[k].mode != game.frames[k - 1].mode) dom = Side::Neutral;  // a referee call
    bool l = false, r = false;
    for (; ti < touches.size() && touches[ti].frame <= k; ++ti) {
      if (!touches[ti].success || touches[ti].frame != k) continue;
      (touches[ti].player.side == Side::Left ? l : r) = true;
    }
    if (l && r)
      dom = Side::Neutral;
    else if (l)
      dom = Side::Left;
    else if (r)
      dom = Side::Right;
    if (game.frames[k].mode == PlayMode::PlayOn) out[k] = dom;
  }
  return out;
}

MatchStats compute_stats(const GameLog& game, const std::vector<Touch>& touches,
                         const std::vector<Event>& events) {
  MatchStats s;
  s.rcg = game.rcg_path;
  s.rcl = game.rcl_path;
  s.version = game.version;
  s.shows = static_cast<int>(game.frames.size());
  s.last_time = game.frames.empty() ? 0 : game.frames.back().time;
  s.result = game.result.value_or("");
  s.from_rcl = game.has_rcl();
  s.teams[0].name = game.left_name;
  s.teams[1].name = game.right_name;
  s.teams[0].goals = game.score_l;
  s.teams[1].goals = game.score_r;

  // Possession.
  const auto dom = dominance(game, touches);
  for (std::size_t k = 0; k < game.frames.size(); ++k) {
    if (game.frames[k].mode != PlayMode::PlayOn) continue;
    ++s.play_on_cycles;
    if (dom[k] == Side::Neutral)
      ++s.neutral_cycles;
    else
      ++s.teams[idx(dom[k])].possession_cycles;
  }

  // Touches.
  for (const auto& t : touches) {
    TeamStats& ts = s.teams[idx(t.player.side)];
    if (t.success) ++s.touches;
    switch (t.kind) {
      case TouchKind::Kick: (t.success ? ts.kicks : ts.kick_faults)++; break;
      case TouchKind::Tackle:
        ++ts.tackles;
        (t.success ? ts.tackles_ok : ts.tackles_failed)++;
        break;
      case TouchKind::Catch:
        if (t.success) ++ts.catches;
        break;
    }
  }

  {
    std::vector<std::uint8_t> sides(game.frames.size(), 0);
    for (const auto& t : touches)
      if (t.success) sides[t.frame] |= t.player.side == Side::Left ? 1 : 2;
    for (auto v : sides) s.contested_steps += v == 3;
  }

  // Events.
  for (const auto& e : events) {
    TeamStats& ts = s.teams[idx(e.from.side)];
    switch (e.type) {
      case EventType::Pass:
        ++ts.passes;
        if (e.success) {
          ++ts.passes_ok;
          ++ts.passes_by_direction[static_cast<int>(e.direction)];
        } else {
          ++ts.passes_failed;
        }
        break;
      case EventType::Shoot:
        ++ts.shots;
        if (e.success) ++ts.shots_scored;
        break;
      case EventType::Dribble: ++ts.dribbles; break;
      case EventType::MultiTouch: ++ts.multi_touches; break;
      case EventType::Interception: ++ts.interceptions; break;
      case EventType::OutOfBounds: ++ts.out_of_bounds; break;
    }
  }

  // Play modes: set pieces, fouls, offsides (counted when a mode begins).
  for (std::size_t k = 0; k < game.frames.size(); ++k) {
    const PlayMode m = game.frames[k].mode;
    if (m == PlayMode::TimeOver) s.finished = true;
    if (k > 0 && m == game.frames[k - 1].mode) continue;
    const int mi = static_cast<int>(m);
    auto pair = [&](PlayMode left) -> TeamStats* {
      const int li = static_cast<int>(left);
      if (mi == li) return &s.teams[0];
      if (mi == li + 1) return &s.teams[1];
      return nullptr;
    };
    if (auto* t = pair(PlayMode::KickOffLeft)) ++t->kick_offs;
    if (auto* t = pair(PlayMode::KickInLeft)) ++t->kick_ins;
    if (auto* t = pair(PlayMode::FreeKickLeft)) ++t->free_kicks;
    if (auto* t = pair(PlayMode::IndFreeKickLeft)) ++t->free_kicks;
    if (auto* t = pair(PlayMode::CornerKickLeft)) ++t->corner_kicks;
    if (auto* t = pair(PlayMode::GoalKickLeft)) ++t->goal_kicks;
    if (auto* t = pair(PlayMode::PenaltyKickLeft)) ++t->penalty_kicks;
    if (auto* t = pair(PlayMode::FoulChargeLeft)) ++t->fouls;
    if (auto* t = pair(PlayMode::FoulPushLeft)) ++t->fouls;
    if (auto* t = pair(PlayMode::OffsideLeft)) ++t->offsides;
    if (auto* t = pair(PlayMode::BackPassLeft)) ++t->back_passes;
    if (auto* t = pair(PlayMode::FreeKickFaultLeft)) ++t->free_kick_faults;
    if (auto* t = pair(PlayMode::CatchFaultLeft)) ++t->catch_faults;
  }

  // Per-show player and ball facts: cards, disconnections, penalty-area entries.
  const Rect area_l = Pitch::penalty_area(Side::Left), area_r = Pitch::penalty_area(Side::Right);
  bool in_l = false, in_r = false;
  std::array<bool, kSlots> seen{}, gone{};
  for (std::size_t k = 0; k < game.frames.size(); ++k) {
    const Frame& f = game.frames[k];
    const Vec2 b{f.ball.x, f.ball.y};
    const bool now_l = area_l.contains(b), now_r = area_r.contains(b);
    if (f.mode == PlayMode::PlayOn) {
      if (now_r && !in_r) ++s.teams[0].penalty_area_entries;  // the left team attacks the right goal
      if (now_l && !in_l) ++s.teams[1].penalty_area_entries;
    }
    in_l = now_l;
    in_r = now_r;
    for (int slot = 0; slot < kSlots; ++slot) {
      const std::uint32_t st = f.players[slot].state;
      const std::uint32_t prev = k > 0 ? game.frames[k - 1].players[slot].state : 0;
      TeamStats& ts = s.teams[slot < kMaxPlayers ? 0 : 1];
      if ((st & ps::kYellowCard) && !(prev & ps::kYellowCard)) ++ts.yellow_cards;
      if ((st & ps::kRedCard) && !(prev & ps::kRedCard)) ++ts.red_cards;
      if (st != 0) {
        seen[slot] = true;
        gone[slot] = false;
      } else if (seen[slot] && !gone[slot]) {
        // rcssserver writes state 0 (DISABLE) for a player that left: a disconnection (a red card
        // also removes the player; it is listed too, with the card counted above).
        gone[slot] = true;
        ts.disconnected.emplace_back(player_of_slot(slot).unum, f.time);
      }
    }
  }
  return s;
}

}  // namespace unison::logstats
