// PenaltyRef: the penalty shoot-out after a drawn match (penalty_shoot_outs).
#include <cmath>
#include <limits>

#include "referee_geometry.hpp"
#include "unison/model/pitch.hpp"
#include "unison/server/match.hpp"
#include "unison/server/referee.hpp"

namespace unison::server {
namespace {

bool is_setup(PlayMode m) { return m == PlayMode::PenaltySetupLeft || m == PlayMode::PenaltySetupRight; }
bool is_ready(PlayMode m) { return m == PlayMode::PenaltyReadyLeft || m == PlayMode::PenaltyReadyRight; }
bool is_taken(PlayMode m) { return m == PlayMode::PenaltyTakenLeft || m == PlayMode::PenaltyTakenRight; }
bool is_result(PlayMode m) {
  return m == PlayMode::PenaltyMissLeft || m == PlayMode::PenaltyMissRight ||
         m == PlayMode::PenaltyScoreLeft || m == PlayMode::PenaltyScoreRight;
}

double size_of(const Match& m, const PlayerState& p) {
  return m.player_types()[static_cast<std::size_t>(p.type_id)].player_size;
}

}  // namespace

void PenaltyRule::freeze_ball(Match& m) {
  // placeBall without a mode change: the ball stops where it is.
  m.place_ball(m.ball().pos);
}

void PenaltyRule::next_kick(Match& m) {
  // penalty_init: the other side takes the next kick, from the penalty spot.
  taker_side_ = opposite(taker_side_);
  const double x = -side_sign(pen_side_) * (Pitch::kHalfLength - m.params().pen_dist_x);
  m.place_ball(Vec2{x, 0.0});
  m.change_mode(sided(PlayMode::PenaltySetupLeft, taker_side_));
}

void PenaltyRule::start(Match& m) {
  const auto& sp = m.params();
  if (started_ || !sp.penalty_shoot_outs || m.mode() == PlayMode::BeforeKickOff ||
      m.mode() == PlayMode::TimeOver)
    return;
  if (m.team(Side::Left).score != m.team(Side::Right).score) return;
  const int maximum =
      sp.half_time_cycles() * sp.nr_normal_halfs + sp.extra_half_time_cycles() * sp.nr_extra_halfs;
  const bool no_time = sp.half_time < 0 && sp.nr_normal_halfs + sp.nr_extra_halfs == 0;
  if (!no_time && !(sp.half_time >= 0 && m.time() >= maximum)) return;
  started_ = true;
  // Coin tosses (rcssserver drand): the goal, then who starts (next_kick flips it once more).
  pen_side_ = m.rng().uniform(0.0, 1.0) < 0.5 ? Side::Left : Side::Right;
  m.clear_ball_catcher();
  m.announce(pen_side_ == Side::Left ? "penalty_onfield_l" : "penalty_onfield_r");
  taker_side_ = m.rng().uniform(0.0, 1.0) < 0.5 ? Side::Left : Side::Right;
  // The goalie defending first is put near that goal, else it hardly reaches it in the setup.
  const Side keeper_side = opposite(pen_side_);
  for (auto& p : m.players())
    if (p.enabled && p.goalie && p.id.side == keeper_side)
      p.pos = Vec2{-side_sign(pen_side_) * (Pitch::kHalfLength - 10.0), 10.0};
  next_kick(m);
}

void PenaltyRule::score(Match& m, Side side) {
  m.change_mode(sided(PlayMode::PenaltyScoreLeft, side));
  ++m.team(side).pen_score;
  ++nr_taken_;
  check_result(m);
}

void PenaltyRule::miss(Match& m, Side side) {
  m.change_mode(sided(PlayMode::PenaltyMissLeft, side));
  ++nr_taken_;
  ++m.team(side).pen_miss;
  check_result(m);
}

void PenaltyRule::foul(Match& m, Side side) {
  m.announce(side == Side::Left ? "penalty_foul_l" : "penalty_foul_r");
  // A foul of the taking side is a miss, one of the defending side a goal.
  if (side == taker_side_)
    miss(m, side);
  else
    score(m, opposite(side));
}

void PenaltyRule::check_result(Match& m) {
  const auto& sp = m.params();
  const int l = m.team(Side::Left).pen_score;
  const int r = m.team(Side::Right).pen_score;
  if (nr_taken_ > 2 * (sp.pen_max_extra_kicks + sp.pen_nr_kicks)) {
    // Out of kicks: a coin toss or a draw.
    if (sp.pen_random_winner)
      m.announce(m.rng().uniform(0.0, 1.0) < 0.5 ? "penalty_winner_l" : "penalty_winner_r");
    else
      m.announce("penalty_draw");
    over_ = true;
  } else if (nr_taken_ > 2 * sp.pen_nr_kicks) {
    // Sudden death: the first complete round with different scores decides.
    if (nr_taken_ % 2 == 0 && l != r) {
      m.announce(l > r ? "penalty_winner_l" : "penalty_winner_r");
      over_ = true;
    }
  } else {
    // In the regular kicks: can one side no longer catch up?
    const int left_kicks = sp.pen_nr_kicks - nr_taken_ / 2;
    int max_l = l + left_kicks;
    int max_r = r + left_kicks;
    if (nr_taken_ % 2 == 1) (taker_side_ == Side::Left ? max_l : max_r) -= 1;
    if (max_l < r) {
      m.announce("penalty_winner_r");
      // rcssserver ends the match at once in this one case (time_over without the result pause).
      m.change_mode(PlayMode::TimeOver);
    } else if (max_r < l) {
      m.announce("penalty_winner_l");
      over_ = true;
    }
  }
}

bool PenaltyRule::players_ok(const Match& m, Side side) const {
  const PlayMode pm = m.mode();
  if (is_result(pm)) return true;
  const double circle = ServerParams::kKickOffClearDistance;
  int outside = 0;
  const PlayerState* outside_player = nullptr;
  const PlayerState* goalie = nullptr;
  for (const auto& p : m.players()) {
    if (!p.enabled || p.id.side != side) continue;
    if (p.goalie) {
      goalie = &p;
      continue;
    }
    if (p.pos.length() > circle - size_of(m, p)) {
      ++outside;
      outside_player = &p;
    }
  }
  if (!goalie) return false;
  bool ok = true;
  const Vec2 ball = m.ball().pos;
  if (side == taker_side_) {
    if (outside == 0) {
      // The goalie takes the kick (nobody else outside the circle).
      if (is_setup(pm) && goalie->pos.dist(ball) <= 2.0) outside_player = goalie;
    } else if (std::fabs(goalie->pos.x) < Pitch::kHalfLength - 1.5 ||
               std::fabs(goalie->pos.y) < Pitch::kPenaltyAreaHalfWidth - 1.5) {
      ok = false;  // the taker side's goalie must wait off the pitch
    } else if (outside > 1) {
      ok = false;  // only the taker outside the circle
    } else if (is_setup(pm) && outside_player && outside_player->pos.dist(ball) > 2.0) {
      ok = false;  // the taker within 2 m of the ball in the setup
    }
  } else {
    if (!is_taken(pm) && (std::fabs(goalie->pos.x) < Pitch::kHalfLength - m.params().pen_max_goalie_dist_x ||
                          std::fabs(goalie->pos.y) > m.params().goal_width * 0.5))
      ok = false;                  // the defending goalie in front of its goal
    if (outside != 0) ok = false;  // everyone else in the centre circle
  }
  if (ok && outside_player) {
    // A player may take a kick again only once all have taken one.
    const auto& taken = side == Side::Left ? taken_l_ : taken_r_;
    if (is_setup(pm) && side == taker_side_ && taken.count(outside_player->id.unum)) ok = false;
  }
  return ok;
}

std::optional<PlayerId> PenaltyRule::candidate_taker(const Match& m) const {
  // The field player nearest to the ball who has not kicked yet; else the goalie.
  const auto& taken = taker_side_ == Side::Left ? taken_l_ : taken_r_;
  std::optional<PlayerId> best, goalie;
  double best_d2 = std::numeric_limits<double>::max();
  for (const auto& p : m.players()) {
    if (!p.enabled || p.id.side != taker_side_ || taken.count(p.id.unum)) continue;
    if (p.goalie) {
      goalie = p.id;
      continue;
    }
    const double d2 = p.pos.dist2(m.ball().pos);
    if (d2 < best_d2) {
      best_d2 = d2;
      best = p.id;
    }
  }
  return best ? best : goalie;
}

void PenaltyRule::place_players(Match& m, Side side) {
  const bool taken = is_taken(m.mode());
  const Vec2 ball = m.ball().pos;
  if (side == taker_side_) {
    const std::optional<PlayerId> taker = last_taker_ ? last_taker_ : candidate_taker(m);
    const double gx = -side_sign(pen_side_) * (Pitch::kHalfLength + 2.0);
    for (auto& p : m.players()) {
      if (!p.enabled || p.id.side != side) continue;
      if (taker && p.id == *taker) {
        if (!taken && p.pos.dist(ball) > 2.0) p.pos = refgeom::circle_edge(ball, 2.0, p.pos);
      } else if (p.goalie) {
        // The taker side's goalie waits beside the goal the kicks go at, off the pitch.
        const Vec2 wait{gx, p.pos.y > 0.0 ? 25.0 : -25.0};
        if (p.pos.dist(wait) > 2.0) p.pos = refgeom::circle_edge(wait, 2.0, p.pos);
      } else {
        const double r = ServerParams::kKickOffClearDistance - size_of(m, p);
        if (p.pos.length() > r) p.pos = refgeom::circle_edge(Vec2{}, r, p.pos);
      }
    }
    return;
  }
  const double line = side_sign(pen_side_) > 0 ? -Pitch::kHalfLength + m.params().pen_max_goalie_dist_x
                                               : Pitch::kHalfLength - m.params().pen_max_goalie_dist_x;
  for (auto& p : m.players()) {
    if (!p.enabled || p.id.side != side) continue;
    if (p.goalie) {
      // The defending goalie back behind the line pen_max_goalie_dist_x from its goal.
      if (!taken) {
        if (pen_side_ == Side::Left && p.pos.x > line) p.pos = Vec2{line - 1.5, 0.0};
        if (pen_side_ == Side::Right && p.pos.x < line) p.pos = Vec2{line + 1.5, 0.0};
      }
    } else {
      const double r = ServerParams::kKickOffClearDistance - size_of(m, p);
      if (p.pos.length() > r) p.pos = refgeom::circle_edge(Vec2{}, r, p.pos);
    }
  }
}

void PenaltyRule::tackle_taken(Match& m, const PlayerState& tackler, double accel_r, bool intentional) {
  const PlayMode pm = m.mode();
  if (!is_penalty_mode(pm)) return;
  const bool decided = pm == PlayMode::PenaltyMissLeft || pm == PlayMode::PenaltyMissRight ||
                       pm == PlayMode::PenaltyScoreLeft || pm == PlayMode::PenaltyScoreRight;
  if (decided) return;
  if (judge_tackle_foul(m, tackler, intentional).any())
    foul(m, tackler.id.side);
  else
    kick_taken(m, tackler, accel_r);
}

void PenaltyRule::kick_taken(Match& m, const PlayerState& kicker, double) {
  const PlayMode pm = m.mode();
  if (!is_penalty_mode(pm)) return;
  const Side side = kicker.id.side;
  if (m.ball_catcher()) {
    // rcssserver: a kick while the goalie holds the ball changes nothing.
  } else if (is_setup(pm)) {
    foul(m, side);  // nobody may kick in the setup
  } else if (!m.params().pen_allow_mult_kicks && is_taken(pm) && side == taker_side_) {
    foul(m, taker_side_);  // the taker touched it twice
  } else if (is_ready(pm) || is_taken(pm)) {
    const auto& taken = taker_side_ == Side::Left ? taken_l_ : taken_r_;
    if (is_ready(pm) && side == taker_side_ && taken.count(kicker.id.unum)) {
      foul(m, taker_side_);  // this player already took a kick
    } else if (last_taker_ && last_taker_->side == taker_side_ && *last_taker_ != kicker.id) {
      foul(m, taker_side_);  // a second attacker played the ball
    } else if (side != taker_side_ && !kicker.goalie) {
      foul(m, opposite(taker_side_));  // a defending field player played the ball
    } else {
      last_taker_ = kicker.id;
    }
  }
  const PlayMode now = m.mode();
  if (now == PlayMode::PenaltyReadyLeft || now == PlayMode::PenaltyReadyRight) {
    auto& taken = now == PlayMode::PenaltyReadyLeft ? taken_l_ : taken_r_;
    taken.insert(kicker.id.unum);
    if (static_cast<int>(taken.size()) == kMaxPlayers) taken.clear();  // everybody kicked: start again
    m.change_mode(now == PlayMode::PenaltyReadyLeft ? PlayMode::PenaltyTakenLeft
                                                    : PlayMode::PenaltyTakenRight);
  } else if (!is_taken(now)) {
    freeze_ball(m);  // a kick that was not allowed does not move the ball
  }
}

void PenaltyRule::ball_caught(Match& m, const PlayerState& goalie) {
  const PlayMode pm = m.mode();
  if (!is_penalty_mode(pm)) return;
  if (is_taken(pm)) {
    if (goalie.id.side == taker_side_)
      foul(m, taker_side_);  // the taker side's goalie
    else if (!refgeom::in_penalty_area(pen_side_, m.ball().pos, m.params().ball_size))
      foul(m, opposite(taker_side_));  // caught outside the area
    else
      miss(m, taker_side_);  // a save
  } else if (is_ready(pm)) {
    foul(m, goalie.id.side);  // caught before the kick
  }
  freeze_ball(m);
}

void PenaltyRule::mode_changed(Match& m, PlayMode pm) {
  if (!is_penalty_mode(m.mode())) return;
  const auto& sp = m.params();
  if (is_setup(pm)) {
    last_taker_.reset();
    timer_ = sp.pen_setup_wait;
  } else if (is_ready(pm)) {
    last_taker_.reset();
    timer_ = sp.pen_ready_wait;
  } else if (is_taken(pm)) {
    timer_ = sp.pen_taken_wait;
  } else if (is_result(pm)) {
    last_taker_.reset();
    timer_ = sp.pen_before_setup_wait;
  } else {
    last_taker_.reset();
  }
}

void PenaltyRule::analyse(Match& m) {
  start(m);
  const PlayMode pm = m.mode();
  if (is_penalty_mode(pm)) {
    if (over_) {
      m.change_mode(PlayMode::TimeOver);
    } else {
      const auto& sp = m.params();
      bool ok_l = players_ok(m, Side::Left);
      bool ok_r = players_ok(m, Side::Right);
      // pen_coach_moves_players: in ready and taken the referee keeps everyone in place.
      if (sp.pen_coach_moves_players && (is_ready(pm) || is_taken(pm))) {
        if (!ok_l) place_players(m, Side::Left);
        if (!ok_r) place_players(m, Side::Right);
        ok_l = ok_r = true;
      }
      auto foul_of_misplaced = [&] {
        const bool ok_taker = taker_side_ == Side::Left ? ok_l : ok_r;
        foul(m, ok_taker ? opposite(taker_side_) : taker_side_);
      };
      if (timer_ == 0) {
        // The phase is over.
        if (sp.pen_coach_moves_players && is_setup(pm)) {
          if (!ok_l) place_players(m, Side::Left);
          if (!ok_r) place_players(m, Side::Right);
          ok_l = ok_r = true;
        }
        if (is_result(pm)) {
          next_kick(m);
        } else if (ok_l && ok_r) {
          if (is_setup(pm))
            m.change_mode(sided(PlayMode::PenaltyReadyLeft, taker_side_));
          else if (is_taken(pm) || is_ready(pm))
            miss(m, taker_side_);  // out of time: missed
        } else {
          foul_of_misplaced();
        }
      } else if (timer_ > 0) {
        --timer_;
        if (is_result(pm)) {
          freeze_ball(m);
        } else if (ok_l && ok_r) {
          const Vec2 b = m.ball().pos;
          const double bs = sp.ball_size;
          const bool crossed = [&] {
            // crossGoalLine towards pen_side_'s goal, between the posts (plus the post radius).
            const double line = (Pitch::kHalfLength + bs) * -side_sign(pen_side_);
            const Vec2 a = prev_ball_;
            if (a.x == b.x || std::fabs(b.x) <= Pitch::kHalfLength + bs ||
                std::fabs(a.x) > Pitch::kHalfLength + bs)
              return false;
            if (side_sign(pen_side_) * b.x >= 0.0) return false;
            const double y = a.y + (b.y - a.y) / (b.x - a.x) * (line - a.x);
            return std::fabs(y) <= sp.goal_width * 0.5 + Pitch::kGoalPostRadius;
          }();
          if (crossed) {
            if (is_taken(pm)) score(m, taker_side_);
            freeze_ball(m);
          } else if (std::fabs(b.x) > Pitch::kHalfLength + bs || std::fabs(b.y) > Pitch::kHalfWidth + bs) {
            freeze_ball(m);
            if (is_taken(pm)) miss(m, taker_side_);
          }
        } else if (is_ready(pm) || is_taken(pm)) {
          if (sp.pen_coach_moves_players) {
            if (!ok_l) place_players(m, Side::Left);
            if (!ok_r) place_players(m, Side::Right);
          } else {
            foul_of_misplaced();
          }
        }
      }
    }
  }
  prev_ball_ = m.ball().pos;
}

}  // namespace unison::server
