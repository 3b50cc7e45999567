#include "paper_strategy.hpp"

#include <cmath>
#include <filesystem>

#include "execution.hpp"
#include "unison/decision/brain.hpp"
#include "unison/decision/situation.hpp"

namespace unison {
namespace {

using coordination::Task;

double r3(double v) { return std::round(v * 1000.0) / 1000.0; }  // the decision log's resolution

std::optional<Vec2> goalie_of_opponents(const WorldModel& wm, int max_age) {
  for (const auto& p : wm.players())
    if (p.side == opposite(wm.side()) && p.goalie && p.age <= max_age) return p.pos;
  return std::nullopt;
}

/// An opponent seen lately is at the ball: a tackle may win it.
bool opponent_at_ball(const WorldModel& wm, const Vec2& ball, const DecisionParams& dp) {
  for (const auto& p : wm.players())
    if (p.side == opposite(wm.side()) && p.age <= dp.tackle_opp_max_age &&
        p.pos.dist(ball) <= dp.tackle_opp_ball_dist)
      return true;
  return false;
}

/// Why the own part is what it is (diagnosis: scripts/handler_classes.py).
std::string rule_of(const coordination::TeamDecision& td) {
  std::string rule = td.sim_yielded                                          ? "sim_yield"
                     : td.yielded                                            ? "yield"
                     : td.took_over == coordination::TakeOver::SilentHandler ? "take:silent"
                     : td.took_over == coordination::TakeOver::PassPlayed    ? "take:pass"
                     : td.took_over == coordination::TakeOver::Unhandled     ? "take:free"
                     : td.release_to && td.kept                              ? "keep:handoff"
                     : td.release_to                                         ? "handoff"
                     : td.kept                                               ? "keep"
                                                                             : "";
  if (td.challenge) rule += "+challenge";
  if (td.i_claimed) rule += "+claimed";
  for (std::size_t i = 0; i < td.claimants.size(); ++i)
    rule += (i == 0 ? " c:" : ",") + std::to_string(td.claimants[i]);
  return rule;
}

}  // namespace

Expected<std::unique_ptr<coordination::Coordinator>> make_coordinator(const FormationSet& formations,
                                                                      const std::string& models_dir,
                                                                      coordination::CoordParams params) {
  const ServerParams sp{};
  const PlayerType type0{};
  const std::string pp = (std::filesystem::path(models_dir) / "projector.nn").string();
  auto proj = predictor::Projector::load(pp, sp, type0);
  if (!proj) return unexpected(proj.error());
  std::optional<predictor::Dynamics> dyn;
  const std::string dp = (std::filesystem::path(models_dir) / "dynamics.nn").string();
  if (std::filesystem::exists(dp)) {
    auto d = predictor::Dynamics::load(dp, sp, type0);
    if (!d) return unexpected(d.error());
    dyn.emplace(std::move(*d));
  }
  return std::make_unique<coordination::Coordinator>(formations, std::move(*proj), std::move(dyn), params);
}

void PaperStrategy::note_sent(const WorldModel& wm, const std::optional<BodyCommand>& body) {
  if (coord_) coord_->note_sent(wm, body);
}

void PaperStrategy::say(const PlayContext& ctx, Decision& d) {
  if (!coord_) return fallback_.say(ctx, d);
  say_.say(ctx.wm, ctx.params, *coord_, own_, d);
}

void PaperStrategy::play_frozen(const PlayContext& ctx, Decision& d) {
  if (!coord_) return fallback_.play_frozen(ctx, d);
  if (!ctx.wm.ball().known || is_move_mode(ctx.wm.play_mode())) return;
  play(ctx, d);
  d.body.reset();
}

void PaperStrategy::play(const PlayContext& ctx, Decision& d) {
  if (!coord_) return fallback_.play(ctx, d);
  const WorldModel& wm = ctx.wm;
  const coordination::TeamDecision td = coord_->decide(wm, ctx.comm);
  d.stuck = coord_->stuck();
  d.rule = rule_of(td);
  d.dead = coord_->dead();
  const bool play_on = wm.play_mode() == PlayMode::PlayOn;
  std::vector<TeamTask> team;
  for (const auto& e : td.team) {
    TeamTask t;
    t.unum = e.unum;
    // Any non-play-on positioning or restart is set_play (decision-log.md).
    const bool sp = !play_on && e.task != Task::Goalie && e.task != Task::NoOperation;
    t.task = sp ? Task::SetPlay : e.task;
    if (!sp) t.partner = e.partner;
    if (e.cost) t.cost = r3(*e.cost);
    if (e.target) t.target = e.target->pos;
    team.push_back(t);
  }
  d.assignment = std::move(team);
  prev_task_ = own_.task;
  prev_partner_ = own_.partner;
  own_.task = td.mine.task;
  own_.partner = td.mine.partner;
  own_.cost = td.mine.cost;
  own_.challenge = td.challenge;
  own_.release_to = td.release_to;
  own_.mate_holds = false;
  for (const auto& e : td.team)
    own_.mate_holds = own_.mate_holds || (e.unum != wm.unum() && coordination::needs_ball(e.task));
  execute_task(ctx, td, d);
  if (!play_on && td.mine.task != Task::Goalie) {
    d.task = Task::SetPlay;
    d.partner.reset();
  } else {
    d.task = td.mine.task;
    d.partner = td.mine.partner;
  }
}

void PaperStrategy::execute_task(const PlayContext& ctx, const coordination::TeamDecision& td, Decision& d) {
  const WorldModel& wm = ctx.wm;
  const DecisionParams& dp = ctx.params;
  Execution x(ctx, d);
  const skills::SkillContext& c = x.skill();
  const coordination::Entry& me = td.mine;
  if (me.target) d.target = me.target->pos;
  if (!wm.ball().known) return x.search_ball();
  const bool kickable = x.kickable();
  const PlayMode mode = wm.play_mode();
  if (wm.goalie() && mode == PlayMode::PlayOn && x.catch_ball(dp.catch_ball_max_age)) return;
  switch (me.task) {
    case Task::GetUnstuck: {
      // Move away from the nearest player (what blocks us): dash in the direction opposite to it.
      std::optional<Vec2> nearest;
      for (const auto& p : wm.players())
        if (p.age <= dp.nearby_max_age && (!nearest || p.pos.dist(c.self.pos) < nearest->dist(c.self.pos)))
          nearest = p.pos;
      const Vec2 away = nearest ? c.self.pos - *nearest : Vec2::polar(1.0, c.self.body + Angle::deg(180.0));
      const double rel = (away.dir() - c.self.body).deg();
      // At full power (the server's maxpower).
      d.body = Dash{c.sp().maxpower, std::round(rel / dp.unstuck_dir_step) * dp.unstuck_dir_step};
      d.action = Action::GetUnstuck;
      return;
    }
    case Task::Shoot2Goal:
      if (kickable && x.shoot(goalie_of_opponents(wm, dp.opponent_max_age))) return;
      break;
    case Task::Pass2Player:
      // Announced: the same pass was said last cycle, in a ball handler's slot when teammates hear
      // us (in the other slots another teammate speaks too and a listener hears only one).
      if (kickable && me.target &&
          !(prev_task_ == Task::Pass2Player && prev_partner_ == me.partner &&
            (!ctx.comm || say_.pass_announced() == me.partner))) {
        // The first cycle of a pass (or of a pass to another receiver than the one said last
        // cycle, or said when another teammate spoke too): keep the ball and say the receiver
        // (PaperSay), so that the receiver, hearing it, decides receive_pass in the cycle of the
        // kick; not when pressed.
        bool pressed = false;
        for (const auto& p : wm.players())
          pressed = pressed || (p.side == opposite(wm.side()) && p.age <= dp.press_max_age &&
                                p.pos.dist(c.self.pos) < dp.pass_commit_free);
        if (!pressed && x.hold(std::nullopt)) {
          d.action = Action::PassPrepare;
          return;
        }
      }
      if (kickable && me.target && x.pass(me.target->pos, me.partner)) return;
      break;
    case Task::Dribble:
      if (kickable && me.target && x.dribble(me.target->pos)) return;
      break;
    case Task::ClearBall:
      if (kickable && x.clear()) return;
      break;
    case Task::Go2Ball:
      if (mode != PlayMode::PlayOn) {
        // Our set play's kicker: go to the ball and wait there for the others.
        if (!kickable)
          x.approach_restart_ball();
        else
          x.wait_at_restart_ball();
        return;
      }
      if (kickable) break;  // the ball came to us before the assignment knew: hold below
      // Tackle an opponent at the ball when it surely works.
      if (opponent_at_ball(wm, c.ball.pos, dp) && x.tackle()) return;
      if (!x.intercept(true)) x.chase(c.ball.pos + c.ball.vel);
      return;
    case Task::ReceivePass:
    case Task::Offer4Pass:
    case Task::Mark:
      if (me.target) {
        const Action a = me.task == Task::ReceivePass  ? Action::Receive
                         : me.task == Task::Offer4Pass ? Action::Offer
                                                       : Action::Mark;
        return x.go_to_state(*me.target, a);
      }
      break;
    case Task::Block:
      if (opponent_at_ball(wm, c.ball.pos, dp) && x.tackle()) return;
      if (me.target) return x.go_to_state(*me.target, Action::Block);
      break;
    case Task::GoHome:
      if (me.target)
        return x.go_home(me.target->pos,
                         mode == PlayMode::PlayOn ? Action::Formation : Action::SetplayPosition);
      break;
    case Task::SetPlay: return x.defend_set_play();
    case Task::Goalie: return x.guard_goal();
    case Task::NoOperation: break;
  }
  // Fallbacks: with the ball, keep it; else look at it.
  if (kickable && x.hold(std::nullopt)) return;
  x.face_ball(dp.face_ball_idle_angle);
  d.action = Action::Wait;
}

}  // namespace unison
