#include "unison/decision/brain.hpp"

#include <algorithm>
#include <cmath>

#include "unison/decision/situation.hpp"
#include "unison/model/pitch.hpp"
#include "unison/sim/closed_form.hpp"
#include "unison/sim/physics.hpp"
#include "unison/worldmodel/say_codec.hpp"

namespace unison {
namespace {

using skills::SkillContext;

Vec2 clamp_to_field(Vec2 p, double margin = 0.0) {
  p.x = std::clamp(p.x, -Pitch::kHalfLength + margin, Pitch::kHalfLength - margin);
  p.y = std::clamp(p.y, -Pitch::kHalfWidth + margin, Pitch::kHalfWidth - margin);
  return p;
}

const PlayerType& type_of_player(const WorldModel& wm, const PlayerEstimate& p) {
  const auto& types = wm.player_types();
  if (p.side == wm.side() && p.unum) {
    const auto t = static_cast<std::size_t>(wm.type_of(*p.unum));
    if (t < types.size()) return types[t];
  }
  return types.front();
}

/// Fastest estimated reach of a team's tracked players (teammates: side == ours).
struct Reach {
  std::optional<int> cycles;
  std::optional<Unum> unum;
};
Reach best_reach(const WorldModel& wm, bool ours, int max_age) {
  Reach r;
  const Side want = ours ? wm.side() : opposite(wm.side());
  for (const auto& p : wm.players()) {
    if (p.side != want || p.age > max_age) continue;
    const auto n = skills::estimate_reach_cycles(type_of_player(wm, p), wm.server_params(), p.pos,
                                                 wm.ball().state, 60, 1.0);
    if (!n) continue;
    const bool better =
        !r.cycles || *n < *r.cycles || (*n == *r.cycles && p.unum && r.unum && *p.unum < *r.unum);
    if (better) r = Reach{n, p.unum};
  }
  return r;
}

double own_x(const WorldModel& wm, const Vec2& global) { return global_to_own(global, wm.side()).x; }

/// Plain distance: is this player the closest to `point` of the teammates it believes in?
bool closest_teammate_to(const WorldModel& wm, Vec2 point) {
  const double my_d = wm.self().state.pos.dist(point);
  for (const auto& p : wm.players())
    if (p.side == wm.side() && p.age <= 20 && p.pos.dist(point) < my_d) return false;
  return true;
}

}  // namespace

std::string_view strategy_name(Strategy s) {
  switch (s) {
    case Strategy::Solo: return "solo";
    case Strategy::Paper: return "paper";
    case Strategy::Default: break;
  }
  return "default";
}

Expected<Strategy> parse_strategy(std::string_view s) {
  if (s == "paper") return Strategy::Paper;
  if (s == "default") return Strategy::Default;
  if (s == "solo") return Strategy::Solo;
  return unexpected("unknown strategy '" + std::string(s) + "' (expected paper, default or solo)");
}

std::string task_of_action(std::string_view action, PlayMode mode) {
  using coordination::Task;
  std::string_view a = action;
  const bool setplay_prefix = a.rfind("setplay_", 0) == 0;
  if (setplay_prefix) a.remove_prefix(8);
  Task t = Task::GoHome;
  if (a == "intercept" || a == "chase")
    t = Task::Go2Ball;
  else if (a == "shoot")
    t = Task::Shoot2Goal;
  else if (a == "pass")
    t = Task::Pass2Player;
  else if (a == "dribble" || a == "hold")
    t = Task::Dribble;
  else if (a == "clear" || a == "kick_forward")
    t = Task::ClearBall;
  else if (a == "tackle")
    t = Task::Block;
  else if (a == "catch" || a == "goalie_position")
    t = Task::Goalie;
  else if (a == "move" || a == "wait_kick_off")
    t = Task::SetPlay;
  // Any non-play-on positioning or restart is set_play (decision-log.md).
  if (mode != PlayMode::PlayOn && t != Task::Goalie) t = Task::SetPlay;
  if (setplay_prefix && t != Task::Goalie) t = Task::SetPlay;
  return std::string(coordination::task_name(t));
}

Decision Brain::decide(const WorldModel& wm) {
  Decision d;
  d.strategy = std::string(
      strategy_name(paper_active() || strategy_ != Strategy::Paper ? strategy_ : Strategy::Default));
  d.comm = comm_;
  const PlayMode mode = wm.play_mode();
  if (mode != last_mode_) {
    last_mode_ = mode;
    mode_start_ = wm.time();
  }
  if (mode == PlayMode::TimeOver) {
    d.action = "idle";
  } else if (wm.self().tackle_expires > 0) {
    // After a tackle the server ignores body commands; the paper's coordinator still runs (its
    // team assignment leaves this player out: no_operation).
    if (paper_active() && wm.ball().known && !is_move_mode(mode)) {
      play_paper(wm, d);
      d.body.reset();
    }
    d.action = "frozen";
  } else if (is_move_mode(mode)) {
    before_kick_off(wm, d);
  } else if (strategy_ == Strategy::Solo) {
    play_solo(wm, d);
  } else if (paper_active()) {
    play_paper(wm, d);
  } else {
    play_default(wm, d);
  }
  neck_and_view(wm, d);
  if (d.task.empty()) d.task = task_of_action(d.action, mode);
  if (d.task == "pass2player" && !d.partner) d.partner = d.receiver;
  if (!comm_) return d;
  if (paper_active()) {
    paper_say(wm, d);
    return d;
  }
  // Tell the team what we know. A listener hears one teammate a cycle (hear_max 1) and every
  // other say only as a short "(hear T our U)" (and each say reaches the 21 others as a datagram),
  // so the ball is said only by the player that believes it is the closest to it and sees it well,
  // and positions alone round-robin over the uniform numbers.
  if (wm.self().localized) {
    const auto& b = wm.ball();
    const bool good_ball = b.known && b.pos_age == 0 && b.seen_dist && *b.seen_dist < params_.say_ball_dist;
    if (good_ball && closest_teammate_to(wm, b.state.pos)) {
      d.say = encode_say(TeamSay{wm.self().state.pos, b.state.pos, b.state.vel});
    } else if (wm.time() % kMaxPlayers + 1 == wm.unum()) {
      d.say = encode_say(TeamSay{wm.self().state.pos, std::nullopt, std::nullopt});
    }
  }
  return d;
}

void Brain::before_kick_off(const WorldModel& wm, Decision& d) {
  const Vec2 home = formations_.get(Situation::BeforeKickOff).home_position(wm.unum(), Vec2{0, 0});
  const Vec2 me = global_to_own(wm.self().state.pos, wm.side());
  d.target = own_to_global(home, wm.side());
  if (!wm.self().localized || me.dist(home) > params_.move_tolerance) {
    d.body = Move{home.x, home.y};
    d.action = "move";
    return;
  }
  const SkillContext c = skill_context(wm);
  const Vec2 centre{0, 0};
  if (std::fabs(((centre - c.self.pos).dir() - c.self.body).deg()) > 15.0)
    d.body = skills::turn_to_point(c, centre);
  d.action = "wait_kick_off";
}

void Brain::play_default(const WorldModel& wm, Decision& d) {
  const SkillContext c = skill_context(wm);
  const auto& ball = wm.ball();
  if (!ball.known) {
    d.body = Turn{60.0};
    d.action = "search_ball";
    return;
  }
  const PlayMode mode = wm.play_mode();
  const Side us = wm.side(), them = opposite(wm.side());
  if (is_kick_off_of(mode, them) || is_set_play_of(mode, them)) return opp_set_play(wm, d);
  if (is_kick_off_of(mode, us) || is_set_play_of(mode, us)) return our_set_play(wm, d, false);

  if (wm.goalie()) {
    if (auto k = skills::goalie_catch(c, params_.skills);
        k && Pitch::penalty_area(us).contains(ball.state.pos) && ball.pos_age <= 1) {
      d.body = *k;
      d.action = "catch";
      return;
    }
  }
  if (sim::ball_kickable(c.self, c.ball, c.type(), c.sp())) return with_ball(wm, d, false);

  // Who gets there first: the same closed-form estimate for me and for everyone I track, so
  // that every teammate computing this reaches the same answer from equal beliefs.
  const auto mine = skills::estimate_reach_cycles(c.type(), c.sp(), c.self.pos, c.ball, 60, 1.0);
  const Reach mate = best_reach(wm, true, 20);
  const Reach opp = best_reach(wm, false, 20);
  d.mate_reach = mate.cycles;
  d.opp_reach = opp.cycles;
  // Tackle an opponent who has the ball when it surely works.
  if (opp.cycles && *opp.cycles == 0) {
    if (auto t = skills::tackle(c, own_to_global({52.5, 0}, us), params_.skills)) {
      d.body = *t;
      d.action = "tackle";
      return;
    }
  }
  bool chase =
      mine && (!mate.cycles || *mine < *mate.cycles + params_.intercept_margin ||
               (*mine == *mate.cycles + params_.intercept_margin && (!mate.unum || wm.unum() < *mate.unum)));
  if (wm.goalie() && chase) {
    // The goalie leaves its goal only for balls it meets inside its own penalty area.
    const Vec2 meet = sim::ball_position_after(c.ball, *mine, c.sp().ball_decay);
    Rect area = Pitch::penalty_area(us);
    chase = area.contains(meet);
  }
  if (chase) {
    if (auto plan = skills::plan_intercept(c, params_.skills)) {
      d.my_reach = plan->cycles;
      d.body = plan->first;
      d.target = plan->point;
      d.action = "intercept";
      return;
    }
    d.body = skills::go_to_point(c, c.ball.pos + c.ball.vel, 0.5);
    d.action = "chase";
    return;
  }
  if (wm.goalie()) return goalie_play(wm, d);
  Situation s = Situation::Normal;
  const int ours = std::min(mine.value_or(1000), mate.cycles.value_or(1000));
  const int theirs = opp.cycles.value_or(1000);
  if (theirs + params_.opp_control_margin < ours) s = Situation::Defense;
  if (ours + params_.opp_control_margin < theirs) s = Situation::Offense;
  formation_position(wm, d, s);
}

void Brain::play_solo(const WorldModel& wm, Decision& d) {
  const SkillContext c = skill_context(wm);
  const auto& ball = wm.ball();
  if (!ball.known) {
    d.body = Turn{60.0};
    d.action = "search_ball";
    return;
  }
  const PlayMode mode = wm.play_mode();
  const Side us = wm.side(), them = opposite(wm.side());
  if (is_kick_off_of(mode, them) || is_set_play_of(mode, them)) return opp_set_play(wm, d);
  if (wm.goalie() && mode == PlayMode::PlayOn) {
    if (auto k = skills::goalie_catch(c, params_.skills);
        k && Pitch::penalty_area(us).contains(ball.state.pos)) {
      d.body = *k;
      d.action = "catch";
      return;
    }
  }
  if (sim::ball_kickable(c.self, c.ball, c.type(), c.sp())) return with_ball(wm, d, true);
  if (closest_teammate_to(wm, c.ball.pos) && (!wm.goalie() || Pitch::penalty_area(us).contains(c.ball.pos))) {
    if (auto plan = skills::plan_intercept(c, params_.skills)) {
      d.my_reach = plan->cycles;
      d.body = plan->first;
      d.target = plan->point;
    } else {
      d.body = skills::go_to_point(c, c.ball.pos, 0.5);
      d.target = c.ball.pos;
    }
    d.action = "chase";
    return;
  }
  if (wm.goalie()) return goalie_play(wm, d);
  formation_position(wm, d, Situation::Normal);
}

void Brain::with_ball(const WorldModel& wm, Decision& d, bool solo) {
  const SkillContext c = skill_context(wm);
  const Side us = wm.side();
  const Vec2 goal = own_to_global({Pitch::kHalfLength, 0}, us);
  std::optional<Vec2> goalie;
  std::vector<Vec2> opps;
  for (const auto& p : wm.players()) {
    if (p.side == us || p.age > 10) continue;
    opps.push_back(p.pos);
    if (p.goalie && p.side == opposite(us)) goalie = p.pos;
  }
  const auto set = [&](const std::optional<skills::KickPlan>& k, std::string action,
                       std::optional<Vec2> target) {
    if (!k) return false;
    d.body = k->first;
    d.action = std::move(action);
    d.target = target;
    return true;
  };
  if (c.self.pos.dist(goal) < params_.shoot_dist) {
    const Vec2 t = skills::shoot_target(c.sp(), us, goalie);
    if (set(skills::shoot(c, us, goalie), "shoot", t)) return;
  }
  // Pass targets: teammates seen lately, in range, with an open lane.
  std::optional<std::pair<double, const PlayerEstimate*>> best;
  for (const auto& p : wm.players()) {
    if (p.side != us || p.age > params_.teammate_max_age) continue;
    const double dist = p.pos.dist(c.ball.pos);
    if (dist < params_.pass_min || dist > params_.pass_max) continue;
    double score;
    if (solo) {
      score = -dist;  // Solo: the nearest teammate, nothing else
    } else {
      bool open = true;
      const Vec2 dir = (p.pos - c.ball.pos).with_length(1.0);
      for (const Vec2& o : opps) {
        const Vec2 rel = o - c.ball.pos;
        const double along = rel.dot(dir);
        if (along < 0.0 || along > dist + 2.0) continue;
        if (std::fabs(rel.cross(dir)) < params_.lane_width + 0.1 * along) open = false;
      }
      if (!open) continue;
      score = own_x(wm, p.pos) - 0.2 * dist;
    }
    if (!best || score > best->first) best = {score, &p};
  }
  if (solo) {
    if (best && set(skills::pass(c, best->second->pos, params_.skills), "pass", best->second->pos)) {
      d.receiver = best->second->unum;
      return;
    }
    const Vec2 t = c.self.pos.dist(goal) < 30.0 ? skills::shoot_target(c.sp(), us, goalie) : goal;
    if (set(skills::kick_to(c, t, c.sp().ball_speed_max), "kick_forward", t)) return;
  } else {
    const Angle forward = (goal - c.self.pos).dir();
    double nearest_opp = 1e9;
    bool cone_free = true;
    for (const Vec2& o : opps) {
      const double dd = o.dist(c.self.pos);
      nearest_opp = std::min(nearest_opp, dd);
      if (dd < params_.dribble_space &&
          std::fabs(((o - c.self.pos).dir() - forward).deg()) < params_.dribble_cone)
        cone_free = false;
    }
    const double me_x = own_x(wm, c.self.pos);
    const bool set_play = is_set_play_of(wm.play_mode(), us) || is_kick_off_of(wm.play_mode(), us);
    if (cone_free && !set_play) {
      Vec2 t = global_to_own(c.self.pos, us) + Vec2{10.0, 0.0};
      t.y = std::clamp(t.y * 0.9, -28.0, 28.0);
      t = own_to_global(clamp_to_field(t, 2.0), us);
      if (auto cmd = skills::dribble(c, t, params_.skills)) {
        d.body = *cmd;
        d.action = "dribble";
        d.target = t;
        return;
      }
    }
    if (best && best->first > me_x - 10.0 &&
        set(skills::pass(c, best->second->pos, params_.skills), "pass", best->second->pos)) {
      d.receiver = best->second->unum;
      return;
    }
    if (me_x < -25.0 || set_play) {
      if (set(skills::clear_ball(c, us), "clear", std::nullopt)) return;
    }
    if (nearest_opp < 3.0) {
      std::optional<Vec2> threat;
      for (const Vec2& o : opps)
        if (o.dist(c.self.pos) == nearest_opp) threat = o;
      if (auto k = skills::hold_ball(c, threat, params_.skills)) {
        d.body = *k;
        d.action = "hold";
        return;
      }
    }
    if (auto cmd = skills::dribble(c, goal, params_.skills)) {
      d.body = *cmd;
      d.action = "dribble";
      d.target = goal;
      return;
    }
  }
  if (auto k = skills::hold_ball(c, std::nullopt, params_.skills)) {
    d.body = *k;
    d.action = "hold";
  }
}

void Brain::our_set_play(const WorldModel& wm, Decision& d, bool solo) {
  const SkillContext c = skill_context(wm);
  const Side us = wm.side();
  const PlayMode mode = wm.play_mode();
  // The kicker: the goalie for goal kicks and balls it holds, else the nearest teammate
  // (ties to the lower number).
  bool me = false;
  const bool goalie_kick =
      mode == sided(PlayMode::GoalKickLeft, us) ||
      (mode == sided(PlayMode::FreeKickLeft, us) && Pitch::penalty_area(us).contains(c.ball.pos) &&
       std::fabs(c.ball.pos.x) > Pitch::kHalfLength - 6.0);
  if (goalie_kick && !solo) {
    me = wm.goalie();
  } else {
    const double my_d = c.self.pos.dist(c.ball.pos);
    me = true;
    for (const auto& p : wm.players()) {
      if (p.side != us || p.age > 20) continue;
      const double pd = p.pos.dist(c.ball.pos);
      if (pd < my_d || (pd == my_d && p.unum && *p.unum < wm.unum())) me = false;
    }
  }
  if (!me) {
    if (solo) return formation_position(wm, d, Situation::Normal);
    return formation_position(wm, d, Situation::SetplayOur);
  }
  if (!sim::ball_kickable(c.self, c.ball, c.type(), c.sp())) {
    const double tol = 0.5 * c.type().kickable_area(c.sp().ball_size);
    d.body = skills::go_to_point(c, c.ball.pos, tol);
    if (!d.body) d.body = skills::turn_to_point(c, c.ball.pos);
    d.target = c.ball.pos;
    d.action = "setplay_approach";
    return;
  }
  if (!solo && wm.time() - mode_start_ < params_.setplay_wait) {
    const Vec2 goal = own_to_global({Pitch::kHalfLength, 0}, us);
    if (std::fabs(((goal - c.self.pos).dir() - c.self.body).deg()) > 10.0)
      d.body = skills::turn_to_point(c, goal);
    d.action = "setplay_wait";
    return;
  }
  with_ball(wm, d, solo);
  d.action = "setplay_" + d.action;
}

void Brain::opp_set_play(const WorldModel& wm, Decision& d) {
  const SkillContext c = skill_context(wm);
  if (wm.goalie()) return goalie_play(wm, d);
  const Vec2 ball_own = clamp_to_field(global_to_own(c.ball.pos, wm.side()));
  Vec2 home =
      own_to_global(formations_.get(Situation::SetplayOpp).home_position(wm.unum(), ball_own), wm.side());
  const Vec2 off = home - c.ball.pos;
  if (off.length() < params_.setplay_clearance)
    home = c.ball.pos + (off.length() > 1e-6 ? off : Vec2{-side_sign(wm.side()) * 1.0, 0.0})
                            .with_length(params_.setplay_clearance);
  home = clamp_to_field(home, -3.0);
  d.target = home;
  d.body = skills::go_to_point(c, home, params_.home_tolerance);
  if (!d.body && std::fabs(((c.ball.pos - c.self.pos).dir() - c.self.body).deg()) > 20.0)
    d.body = skills::turn_to_point(c, c.ball.pos);
  d.action = "setplay_defend";
}

void Brain::formation_position(const WorldModel& wm, Decision& d, Situation s) {
  const SkillContext c = skill_context(wm);
  const Vec2 ball_own = clamp_to_field(global_to_own(c.ball.pos, wm.side()));
  const Vec2 home = own_to_global(formations_.get(s).home_position(wm.unum(), ball_own), wm.side());
  const double dist = c.self.pos.dist(home);
  const double power = c.self.stamina < params_.low_stamina ? 50.0 : dist > 6.0 ? 100.0 : 70.0;
  d.target = home;
  d.body = skills::go_to_point(c, home, params_.home_tolerance, power, params_.skills);
  if (!d.body && std::fabs(((c.ball.pos - c.self.pos).dir() - c.self.body).deg()) > 30.0)
    d.body = skills::turn_to_point(c, c.ball.pos);
  switch (s) {
    case Situation::Offense: d.action = "formation_offense"; break;
    case Situation::Defense: d.action = "formation_defense"; break;
    case Situation::SetplayOur: d.action = "setplay_position"; break;
    default: d.action = "formation"; break;
  }
}

void Brain::goalie_play(const WorldModel& wm, Decision& d) {
  const SkillContext c = skill_context(wm);
  const Vec2 p = skills::goalie_position(c.ball.pos, wm.side());
  d.target = p;
  d.body = skills::go_to_point(c, p, 0.5);
  if (!d.body && std::fabs(((c.ball.pos - c.self.pos).dir() - c.self.body).deg()) > 15.0)
    d.body = skills::turn_to_point(c, c.ball.pos);
  d.action = "goalie_position";
}

namespace {

/// Someone (this agent or a player of either side seen in the last 3 cycles) may kick the ball
/// next step: it is within kickable reach of the ball's next position, plus a step of running.
/// Its velocity can then change in a way that only a sighting shows.
bool kick_soon(const WorldModel& wm) {
  const auto& ball = wm.ball();
  if (!ball.known) return false;
  const Vec2 next = ball.state.pos + ball.state.vel;
  const PlayerType& t = wm.my_type();
  const double reach = t.kickable_margin + t.player_size + wm.server_params().ball_size + 1.0;
  if (wm.self().state.pos.dist(next) < reach) return true;
  for (const auto& p : wm.players())
    if (p.age <= 3 && (p.pos + p.vel).dist(next) < reach) return true;
  return false;
}

}  // namespace

void Brain::neck_and_view(const WorldModel& wm, Decision& d) {
  const SkillContext c = skill_context(wm);
  // (move) does not turn; a move mode step does not move the player either.
  const Angle body_next = skills::body_after(c, d.body);
  const auto& ball = wm.ball();
  // info_age: a ball a teammate just told us about is looked at as if we had seen it.
  if (ball.known && ball.info_age() <= 4) {
    d.neck = skills::neck_to_point(c, body_next, ball.state.pos + ball.state.vel);
  } else {
    d.neck = skills::neck_scan(c, body_next, wm.time());
  }
  if (d.neck && std::fabs(d.neck->moment) < 0.5) d.neck.reset();
  std::optional<double> dist;
  if (ball.known) dist = ball.state.pos.dist(c.self.pos);
  const ViewWidth w = skills::choose_view_width(dist, ball.known ? ball.info_age() : 1000, kick_soon(wm));
  if (w != wm.self().view_width) d.view = w;
}

}  // namespace unison
