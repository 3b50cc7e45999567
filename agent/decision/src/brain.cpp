#include "unison/decision/brain.hpp"

#include <cmath>

#include "unison/decision/situation.hpp"

namespace unison {

Brain::Brain(const FormationSet& formations, Strategy strategy, DecisionParams params,
             std::unique_ptr<coordination::Coordinator> coordinator)
    : formations_(formations),
      kind_(strategy),
      params_(params),
      strategy_(make_strategy(strategy, std::move(coordinator))) {}

void Brain::set_coordinator(std::unique_ptr<coordination::Coordinator> c) {
  strategy_ = make_strategy(kind_, std::move(c));
}

void Brain::note_sent(const WorldModel& wm, const std::optional<BodyCommand>& body) {
  strategy_->note_sent(wm, body);
}

Decision Brain::decide(const WorldModel& wm) {
  Decision d;
  d.strategy = strategy_->active();
  d.comm = comm_;
  const PlayMode mode = wm.play_mode();
  if (mode != last_mode_) {
    last_mode_ = mode;
    mode_start_ = wm.time();
  }
  const PlayContext ctx{wm, formations_, params_, mode_start_, comm_};
  if (mode == PlayMode::TimeOver) {
    d.action = Action::Idle;
  } else if (wm.self().tackle_expires > 0) {
    // After a tackle the server ignores body commands.
    strategy_->play_frozen(ctx, d);
    d.action = Action::Frozen;
  } else if (is_move_mode(mode)) {
    before_kick_off(wm, d);
  } else {
    strategy_->play(ctx, d);
  }
  neck_and_view(wm, d);
  if (!d.task) d.task = task_of_action(d.action, mode);
  if (d.task == coordination::Task::Pass2Player && !d.partner) d.partner = d.receiver;
  if (comm_) strategy_->say(ctx, d);
  return d;
}

void Brain::before_kick_off(const WorldModel& wm, Decision& d) const {
  const Vec2 home = formations_.get(Situation::BeforeKickOff).home_position(wm.unum(), Vec2{0, 0});
  const Vec2 me = global_to_own(wm.self().state.pos, wm.side());
  d.target = own_to_global(home, wm.side());
  if (!wm.self().localized || me.dist(home) > params_.move_tolerance) {
    d.body = Move{home.x, home.y};
    d.action = Action::Move;
    return;
  }
  const skills::SkillContext c = skill_context(wm);
  const Vec2 centre{0, 0};
  if (std::fabs(((centre - c.self.pos).dir() - c.self.body).deg()) > params_.face_centre_angle)
    d.body = skills::turn_to_point(c, centre);
  d.action = Action::WaitKickOff;
}

/// Someone (this agent or a player of either side seen lately) may kick the ball next step: it
/// is within kickable reach of the ball's next position, plus a step of running. Its velocity can
/// then change in a way that only a sighting shows.
bool Brain::kick_soon(const WorldModel& wm) const {
  const auto& ball = wm.ball();
  if (!ball.known) return false;
  const Vec2 next = ball.state.pos + ball.state.vel;
  const PlayerType& t = wm.my_type();
  const double reach =
      t.kickable_margin + t.player_size + wm.server_params().ball_size + params_.kick_soon_run;
  if (wm.self().state.pos.dist(next) < reach) return true;
  for (const auto& p : wm.players())
    if (p.age <= params_.nearby_max_age && (p.pos + p.vel).dist(next) < reach) return true;
  return false;
}

void Brain::neck_and_view(const WorldModel& wm, Decision& d) const {
  const skills::SkillContext c = skill_context(wm);
  // (move) does not turn; a move mode step does not move the player either.
  const Angle body_next = skills::body_after(c, d.body);
  const auto& ball = wm.ball();
  // info_age: a ball a teammate just told us about is looked at as if we had seen it.
  if (ball.known && ball.info_age() <= params_.ball_look_max_age) {
    d.neck = skills::neck_to_point(c, body_next, ball.state.pos + ball.state.vel);
  } else {
    d.neck = skills::neck_scan(c, body_next, wm.time());
  }
  if (d.neck && std::fabs(d.neck->moment) < params_.neck_min_moment) d.neck.reset();
  std::optional<double> dist;
  if (ball.known) dist = ball.state.pos.dist(c.self.pos);
  // Without a ball distance choose_view_width does not read the age.
  const ViewWidth w = skills::choose_view_width(dist, ball.known ? ball.info_age() : 0, kick_soon(wm));
  if (w != wm.self().view_width) d.view = w;
}

}  // namespace unison
