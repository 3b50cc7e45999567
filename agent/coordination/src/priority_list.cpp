#include "unison/coordination/priority_list.hpp"

#include <algorithm>
#include <cmath>

#include "unison/sim/closed_form.hpp"
#include "view_frame.hpp"

namespace unison::coordination {
namespace {

/// The offside line in the own frame: the second-last opponent's x, at least the ball's.
double offside_line(const TeamView& v) {
  std::optional<double> last, second;  // the two largest opponent x
  for (const auto& o : v.opps) {
    const double x = to_own(v, o.pos).x;
    if (!last || x > *last) {
      second = last;
      last = x;
    } else if (!second || x > *second) {
      second = x;
    }
  }
  const double ball_x = to_own(v, v.ball.pos).x;
  return second ? std::max({*second, ball_x, 0.0}) : std::max(ball_x, 0.0);
}

}  // namespace

Vec2 home_of(const TeamView& v, const Mate& r, Phase phase, const FormationSet& f, const CoordParams& p) {
  Situation s = Situation::Normal;
  switch (phase) {
    case Phase::Offense: s = Situation::Offense; break;
    case Phase::Defense: s = Situation::Defense; break;
    case Phase::OurSetPlay: s = Situation::SetplayOur; break;
    case Phase::OppSetPlay: s = Situation::SetplayOpp; break;
  }
  const Vec2 ball_own = clamp_to_field(to_own(v, v.ball.pos), 0.0);
  Vec2 home = to_global(v, f.get(s).home_position(r.unum, ball_own));
  if (phase == Phase::OppSetPlay) {
    // Keep the set-play distance from the ball (a home on the ball: towards our goal).
    constexpr double kMinOffset = 1e-6;  // [m] a shorter offset has no direction
    const double clearance = ServerParams::kCenterCircleR + p.setplay_clear_margin;
    const Vec2 off = home - v.ball.pos;
    if (off.length() < clearance)
      home = v.ball.pos + (off.length() > kMinOffset ? off : own_goal(v) - v.ball.pos).with_length(clearance);
    home = clamp_to_field(home, -p.setplay_home_outside);
  }
  return home;
}

std::vector<Slot> priority_list(const TeamView& v, Phase phase, const CostModel& m, const CoordParams& p) {
  std::vector<Slot> s;
  for (const auto& r : v.mates)
    if (r.stuck) s.push_back({Task::GetUnstuck, 0, std::nullopt});
  const int n = static_cast<int>(v.mates.size());
  const auto add_n = [&](Task t, int k) {
    for (int i = 0; i < k; ++i) s.push_back({t, i, std::nullopt});
  };
  const Vec2 ball_own = to_own(v, v.ball.pos);
  switch (phase) {
    case Phase::Offense: {
      for (Task t : {Task::Shoot2Goal, Task::Pass2Player, Task::Dribble, Task::ClearBall, Task::Go2Ball,
                     Task::ReceivePass})
        s.push_back({t, 0, std::nullopt});
      const double line = offside_line(v) - p.offer_offside_margin;
      for (int i = 0; i < p.offer_count; ++i) {
        // Alternately left and right, each further pair farther out.
        const double side = (i % 2 == 0 ? 1.0 : -1.0) * p.offer_side * (1.0 + i / 2);
        Vec2 o{std::min(ball_own.x + p.offer_ahead, line), ball_own.y + side};
        if (std::fabs(o.y) > Pitch::kHalfWidth - p.offer_inside)
          o.y = ball_own.y - side * p.offer_mirror_share;  // mirrored inside the field
        o = to_global(v, clamp_to_field(o, p.offer_inside));
        s.push_back({Task::Offer4Pass, i, stand_at(o, v.ball.pos)});
      }
      break;
    }
    case Phase::Defense: {
      s.push_back({Task::Go2Ball, 0, std::nullopt});
      const Vec2 b2 = sim::ball_position_after(v.ball, p.block_lead_cycles, m.prm().server.ball_decay);
      const Vec2 blk = clamp_to_field(b2 + (own_goal(v) - b2).with_length(p.block_dist), p.block_inside);
      s.push_back({Task::Block, 0, stand_at(blk, v.ball.pos)});
      // Mark the opponents in our half nearest to our goal, but not the one at the ball.
      std::vector<const Opponent*> cand;
      const Opponent* at_ball = nullptr;
      for (const auto& o : v.opps)
        if (!at_ball || o.pos.dist(v.ball.pos) < at_ball->pos.dist(v.ball.pos)) at_ball = &o;
      for (const auto& o : v.opps)
        if (&o != at_ball && !o.goalie && to_own(v, o.pos).x < p.mark_zone_x) cand.push_back(&o);
      std::sort(cand.begin(), cand.end(), [&](const Opponent* a, const Opponent* b) {
        return a->pos.dist(own_goal(v)) < b->pos.dist(own_goal(v));
      });
      for (int i = 0; i < p.mark_count && i < static_cast<int>(cand.size()); ++i) {
        const Vec2 o = cand[static_cast<std::size_t>(i)]->pos;
        const Vec2 mk = o + (own_goal(v) - o).with_length(p.mark_dist);
        s.push_back({Task::Mark, i, stand_at(mk, v.ball.pos)});
      }
      break;
    }
    case Phase::OurSetPlay: {
      s.push_back({Task::Go2Ball, 0, std::nullopt});
      for (int i = 0; i < p.offer_count; ++i) {
        const double side = (i % 2 == 0 ? 1.0 : -1.0) * p.offer_side;
        Vec2 o{ball_own.x + p.offer_ahead, ball_own.y + side};
        if (std::fabs(o.y) > Pitch::kHalfWidth - p.offer_inside)
          o.y = ball_own.y - side * p.offer_mirror_share;
        o = to_global(v, clamp_to_field(o, p.offer_inside));
        // Set plays: the offer point stays outside the 9.15 m circle the opponents keep.
        s.push_back({Task::Offer4Pass, i, stand_at(o, v.ball.pos)});
      }
      break;
    }
    case Phase::OppSetPlay: add_n(Task::SetPlay, n); break;
  }
  if (phase != Phase::OppSetPlay) add_n(Task::GoHome, n);
  s.push_back({Task::Goalie, 0, std::nullopt});
  return s;
}

}  // namespace unison::coordination
