// The Paper strategy: executes the task agent/coordination assigns to this player, each task
// mapped to a target state reached with the skills (go2ball: plan_intercept; receive_pass,
// offer4pass, block, mark: the go-to-state driver P was trained on; the ball actions: kick skills).

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "unison/decision/brain.hpp"
#include "unison/decision/situation.hpp"
#include "unison/model/pitch.hpp"
#include "unison/predictor/drive.hpp"
#include "unison/sim/physics.hpp"
#include "unison/worldmodel/say_codec.hpp"

namespace unison {
namespace {

using coordination::Task;
using skills::SkillContext;

double r3(double v) { return std::round(v * 1000.0) / 1000.0; }

std::optional<Vec2> goalie_of_opponents(const WorldModel& wm) {
  for (const auto& p : wm.players())
    if (p.side == opposite(wm.side()) && p.goalie && p.age <= 10) return p.pos;
  return std::nullopt;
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

void Brain::note_sent(const WorldModel& wm, const std::optional<BodyCommand>& body) {
  if (coord_) coord_->note_sent(wm, body);
}

void Brain::play_paper(const WorldModel& wm, Decision& d) {
  const coordination::TeamDecision td = coord_->decide(wm, comm_);
  d.stuck = coord_->stuck();
  // Why the own part is what it is (diagnosis: scripts/handler_classes.py).
  d.rule = td.sim_yielded                                          ? "sim_yield"
           : td.yielded                                            ? "yield"
           : td.took_over == coordination::TakeOver::SilentHandler ? "take:silent"
           : td.took_over == coordination::TakeOver::PassPlayed    ? "take:pass"
           : td.took_over == coordination::TakeOver::Unhandled     ? "take:free"
           : td.release_to && td.kept                              ? "keep:handoff"
           : td.release_to                                         ? "handoff"
           : td.kept                                               ? "keep"
                                                                   : "";
  if (td.challenge) d.rule += "+challenge";
  if (td.i_claimed) d.rule += "+claimed";
  for (std::size_t i = 0; i < td.claimants.size(); ++i)
    d.rule += (i == 0 ? " c:" : ",") + std::to_string(td.claimants[i]);
  d.dead = coord_->dead();
  const bool play_on = wm.play_mode() == PlayMode::PlayOn;
  std::vector<TeamTask> team;
  for (const auto& e : td.team) {
    TeamTask t;
    t.unum = e.unum;
    // Any non-play-on positioning or restart is set_play (decision-log.md).
    const bool sp = !play_on && e.task != Task::Goalie && e.task != Task::NoOperation;
    t.task = std::string(coordination::task_name(sp ? Task::SetPlay : e.task));
    if (!sp) t.partner = e.partner;
    if (e.cost) t.cost = r3(*e.cost);
    if (e.target) t.target = e.target->pos;
    team.push_back(std::move(t));
  }
  d.assignment = std::move(team);
  paper_prev_task_ = paper_task_;
  paper_prev_partner_ = paper_partner_;
  paper_task_ = td.mine.task;
  paper_partner_ = td.mine.partner;
  paper_cost_ = td.mine.cost;
  paper_challenge_ = td.challenge;
  paper_release_to_ = td.release_to;
  paper_mate_holds_ = false;
  for (const auto& e : td.team)
    paper_mate_holds_ = paper_mate_holds_ || (e.unum != wm.unum() && coordination::needs_ball(e.task));
  execute_task(wm, td, d);
  if (!play_on && td.mine.task != Task::Goalie) {
    d.task = "set_play";
    d.partner.reset();
  } else {
    d.task = std::string(coordination::task_name(td.mine.task));
    d.partner = td.mine.partner;
  }
}

void Brain::execute_task(const WorldModel& wm, const coordination::TeamDecision& td, Decision& d) {
  const SkillContext c = skill_context(wm);
  const auto& ball = wm.ball();
  const Side us = wm.side();
  const coordination::Entry& me = td.mine;
  if (me.target) d.target = me.target->pos;
  if (!ball.known) {
    d.body = Turn{60.0};
    d.action = "search_ball";
    return;
  }
  const bool kickable = sim::ball_kickable(c.self, c.ball, c.type(), c.sp());
  const PlayMode mode = wm.play_mode();
  if (wm.goalie() && mode == PlayMode::PlayOn) {
    if (auto k = skills::goalie_catch(c, params_.skills);
        k && Pitch::penalty_area(us).contains(ball.state.pos) && ball.pos_age <= 1) {
      d.body = *k;
      d.action = "catch";
      return;
    }
  }
  // The standing target states (receive_pass, offer4pass, block, mark): the go-to-state driver,
  // at reduced power when tired.
  const auto go_to_target = [&](const char* action) {
    if (!me.target) return false;
    d.action = action;
    if (c.self.stamina < params_.low_stamina) {
      d.body = skills::go_to_pose(c, me.target->pos, me.target->body, 0.5, 10.0, 50.0, params_.skills);
    } else {
      d.body = predictor::drive_to_state(c, *me.target);
    }
    if (!d.body && std::fabs(((c.ball.pos - c.self.pos).dir() - c.self.body).deg()) > 30.0)
      d.body = skills::turn_to_point(c, c.ball.pos);
    return true;
  };
  const auto kick = [&](const std::optional<skills::KickPlan>& k, const char* action) {
    if (!k) return false;
    d.body = k->first;
    d.action = action;
    return true;
  };
  switch (me.task) {
    case Task::GetUnstuck: {
      // Move away from the nearest player (what blocks us): dash in the direction opposite to it.
      std::optional<Vec2> nearest;
      for (const auto& p : wm.players())
        if (p.age <= 3 && (!nearest || p.pos.dist(c.self.pos) < nearest->dist(c.self.pos))) nearest = p.pos;
      const Vec2 away = nearest ? c.self.pos - *nearest : Vec2::polar(1.0, c.self.body + Angle::deg(180.0));
      const double rel = (away.dir() - c.self.body).deg();
      d.body = Dash{100.0, std::round(rel / 45.0) * 45.0};
      d.action = "get_unstuck";
      return;
    }
    case Task::Shoot2Goal:
      if (kickable && kick(skills::shoot(c, us, goalie_of_opponents(wm)), "shoot")) {
        d.target = skills::shoot_target(c.sp(), us, goalie_of_opponents(wm));
        return;
      }
      break;
    case Task::Pass2Player:
      // Announced: the same pass was said last cycle, in a ball handler's slot when teammates hear
      // us (in the other slots another teammate speaks too and a listener hears only one).
      if (kickable && me.target &&
          !(paper_prev_task_ == Task::Pass2Player && paper_prev_partner_ == me.partner &&
            (!comm_ || pass_announced_ == me.partner))) {
        // The first cycle of a pass (or of a pass to another receiver than the one said last
        // cycle, or said when another teammate spoke too): keep the ball and say the receiver
        // (paper_say), so that the receiver, hearing it, decides receive_pass in the cycle of the
        // kick; not when pressed.
        bool pressed = false;
        for (const auto& p : wm.players())
          pressed = pressed || (p.side == opposite(us) && p.age <= 2 &&
                                p.pos.dist(c.self.pos) < params_.pass_commit_free);
        if (!pressed) {
          if (auto k = skills::hold_ball(c, std::nullopt, params_.skills)) {
            d.body = *k;
            d.action = "pass_prepare";
            return;
          }
        }
      }
      if (kickable && me.target && kick(skills::pass(c, me.target->pos, params_.skills), "pass")) {
        d.receiver = me.partner;
        return;
      }
      break;
    case Task::Dribble:
      if (kickable && me.target) {
        if (auto cmd = skills::dribble(c, me.target->pos, params_.skills)) {
          d.body = *cmd;
          d.action = "dribble";
          return;
        }
      }
      break;
    case Task::ClearBall:
      if (kickable && kick(skills::clear_ball(c, us), "clear")) return;
      break;
    case Task::Go2Ball: {
      if (mode != PlayMode::PlayOn) {
        // Our set play's kicker: go to the ball and wait there for the others.
        if (!kickable) {
          const double tol = 0.5 * c.type().kickable_area(c.sp().ball_size);
          d.body = skills::go_to_point(c, c.ball.pos, tol);
          if (!d.body) d.body = skills::turn_to_point(c, c.ball.pos);
          d.action = "setplay_approach";
        } else {
          const Vec2 goal = own_to_global({Pitch::kHalfLength, 0}, us);
          if (std::fabs(((goal - c.self.pos).dir() - c.self.body).deg()) > 10.0)
            d.body = skills::turn_to_point(c, goal);
          d.action = "setplay_wait";
        }
        return;
      }
      if (kickable) break;  // the ball came to us before the assignment knew: hold below
      // Tackle an opponent at the ball when it surely works.
      for (const auto& p : wm.players()) {
        if (p.side != opposite(us) || p.age > 1 || p.pos.dist(c.ball.pos) > 1.2) continue;
        if (auto t = skills::tackle(c, own_to_global({52.5, 0}, us), params_.skills)) {
          d.body = *t;
          d.action = "tackle";
          return;
        }
      }
      if (auto plan = skills::plan_intercept(c, params_.skills)) {
        d.my_reach = plan->cycles;
        d.body = plan->first;
        d.target = plan->point;
        d.action = "intercept";
        if (!d.body) d.body = skills::turn_to_point(c, c.ball.pos);
        return;
      }
      d.body = skills::go_to_point(c, c.ball.pos + c.ball.vel, 0.5);
      d.action = "chase";
      return;
    }
    case Task::ReceivePass:
      if (go_to_target("receive")) return;
      break;
    case Task::Offer4Pass:
      if (go_to_target("offer")) return;
      break;
    case Task::Mark:
      if (go_to_target("mark")) return;
      break;
    case Task::Block:
      for (const auto& p : wm.players()) {
        if (p.side != opposite(us) || p.age > 1 || p.pos.dist(c.ball.pos) > 1.2) continue;
        if (auto t = skills::tackle(c, own_to_global({52.5, 0}, us), params_.skills)) {
          d.body = *t;
          d.action = "tackle";
          return;
        }
      }
      if (go_to_target("block")) return;
      break;
    case Task::GoHome:
      if (me.target) {
        const double dist = c.self.pos.dist(me.target->pos);
        const double power = c.self.stamina < params_.low_stamina ? 50.0 : dist > 6.0 ? 100.0 : 70.0;
        d.body = skills::go_to_point(c, me.target->pos, params_.home_tolerance, power, params_.skills);
        if (!d.body && std::fabs(((c.ball.pos - c.self.pos).dir() - c.self.body).deg()) > 30.0)
          d.body = skills::turn_to_point(c, c.ball.pos);
        d.action = mode == PlayMode::PlayOn ? "formation" : "setplay_position";
        return;
      }
      break;
    case Task::SetPlay: return opp_set_play(wm, d);
    case Task::Goalie: return goalie_play(wm, d);
    case Task::NoOperation: break;
  }
  // Fallbacks: with the ball, keep it; else look at it.
  if (kickable) {
    if (auto k = skills::hold_ball(c, std::nullopt, params_.skills)) {
      d.body = *k;
      d.action = "hold";
      return;
    }
  }
  if (std::fabs(((c.ball.pos - c.self.pos).dir() - c.self.body).deg()) > 20.0)
    d.body = skills::turn_to_point(c, c.ball.pos);
  d.action = "wait";
}

void Brain::paper_say(const WorldModel& wm, Decision& d) {
  // Minimal communication: the key features (own position, the ball when seen this or last
  // cycle, the stuck flag) on the speaking schedule (coordination::speaks_now), so that the one
  // teammate a listener can hear per cycle (hear_max 1) is the one that matters.
  // The intent (SayIntent) is said too: handling the ball at which cost, the pass receiver. A
  // passer speaks whenever it passes (the receiver must hear it before the kick).
  if (!wm.self().localized) {
    coord_->note_said(std::nullopt, wm.time());
    pass_announced_.reset();
    return;
  }
  const bool handles = paper_task_ && coordination::is_ball_handling(*paper_task_);
  const bool passes = paper_task_ == Task::Pass2Player && paper_partner_;
  const bool challenges = paper_challenge_.has_value() && !handles;
  const auto& b = wm.ball();
  // A kick (or a tackle in play_on) this cycle: the ball it sends (coordination::ball_after_own_kick,
  // ball_after_own_tackle). A kick that plays the ball away is said at once, whatever the schedule,
  // so that the teammates learn of it one cycle later instead of when they next see the ball (the
  // receiver of a pass goes to it, the others stop believing the kicker holds it).
  std::optional<coordination::KickedBall> kicked;
  if (d.body && b.known &&
      (wm.play_mode() == PlayMode::PlayOn || coordination::our_restart(wm.play_mode(), wm.side()))) {
    if (const auto* k = std::get_if<Kick>(&*d.body)) {
      kicked =
          coordination::ball_after_own_kick(wm.self().state, b.state, *k, wm.my_type(), wm.server_params());
    } else if (const auto* tk = std::get_if<Tackle>(&*d.body);
               tk && wm.play_mode() == PlayMode::PlayOn && coord_->params().open_play_handoff) {
      kicked = coordination::ball_after_own_tackle(wm.self().state, b.state, *tk, wm.my_type(),
                                                   wm.server_params());
    }
  }
  const bool kicks_away = kicked && kicked->leaves;
  // The incumbent that may no longer play its ball, or is stuck, hands it over
  // (TeamDecision::release_to) at once, whatever the schedule: its receiver takes it next cycle.
  const bool releases = paper_release_to_ && !kicked && wm.play_mode() == PlayMode::PlayOn && b.known;
  // The round-robin turn (not a ball handler's slot) is skipped while a teammate holds the ball:
  // its kick is said whatever the schedule (kicks_away, a pass), and a listener hears only one
  // teammate per cycle, so a round-robin say would hide the kick from half of the team (the pass
  // receiver among them).
  // Not play_on and not our restart (their set play, a stoppage): nobody handles the ball, and
  // every cycle goes round-robin (speaks_now). Measured over 32 games (seeds 1-32): one on the
  // ball 97.51 -> 97.63%, pass-match 81.9 -> 83.6%.
  const bool ball_handled =
      wm.play_mode() == PlayMode::PlayOn || coordination::our_restart(wm.play_mode(), wm.side());
  // (Not kept: a claimant that stops handling the ball in a round-robin cycle, where its claim
  // stands, saying so at once: 16 games, seeds 1-16, exactly one on the ball 98.24 -> 97.98%.)
  const bool rr_silent =
      ball_handled && !handles && !coordination::handler_slot(wm.time()) && paper_mate_holds_;
  if (!passes && !challenges && !kicks_away && !releases &&
      (rr_silent || !coordination::speaks_now(wm.time(), wm.unum(), handles, ball_handled))) {
    coord_->note_said(std::nullopt, wm.time());
    pass_announced_.reset();
    return;
  }
  TeamSay s{wm.self().state.pos, std::nullopt, std::nullopt, coord_->stuck()};
  if (kicked) {
    s.ball = kicked->said.pos;
    s.ball_vel = kicked->said.vel;
  } else if ((b.known && b.pos_age <= 1 && !b.from_heard) || releases) {
    s.ball = b.state.pos;
    s.ball_vel = b.state.vel;
  }
  SayIntent in;
  // The ball leaves with a shot or a clearance (not the first kick of a two-kick plan, after which
  // the ball is still at the foot), and a tackle freezes the player: its claim ends now.
  // Unless its own view, with the ball it sent, has it chase that ball (claim_after_kick): then it
  // says that claim.
  const bool away = (d.action == "shoot" || d.action == "clear") && (!kicked || kicked->leaves);
  const std::optional<double> chase = away && kicked && handles && coord_->params().claim_after_kick
                                          ? coord_->claim_after_kick(wm, kicked->said)
                                          : std::nullopt;
  // Our restart kicker's kick that leaves it: said as a pass to the teammate its view sends to the
  // ball (it may not touch the ball again before another player did). In play_on so are a shot or
  // clearance it does not chase and a tackle (it is frozen), as a handoff (TeamSay::handoff).
  const std::optional<Unum> handoff =
      kicks_away && handles
          ? coord_->handoff_after_kick(wm, kicked->said, (away && !chase) || d.action == "tackle")
          : std::nullopt;
  const bool leaves = (away && !chase) || d.action == "tackle";
  in.handling = handles && !leaves && wm.play_mode() == PlayMode::PlayOn;
  if (challenges && wm.play_mode() == PlayMode::PlayOn) {
    in.handling = true;
    in.cost = static_cast<int>(
        std::lround(std::clamp(*paper_challenge_, 0.0, static_cast<double>(kSayIntentMaxCost))));
  } else if (in.handling) {
    const bool holding = paper_task_ != Task::Go2Ball && !chase;
    const double cost = chase.value_or(paper_cost_.value_or(kSayIntentMaxCost));
    in.cost =
        holding
            ? 0
            : static_cast<int>(std::lround(std::clamp(cost, 0.0, static_cast<double>(kSayIntentMaxCost))));
    if (passes) in.pass_to = paper_partner_;
  }
  if (handoff) in = SayIntent{true, 0, handoff};
  if (releases) in = SayIntent{true, 0, paper_release_to_};
  s.handoff = handoff.has_value() || releases;
  pass_announced_.reset();
  if (in.pass_to && !handoff && !releases && coordination::handler_slot(wm.time()))
    pass_announced_ = in.pass_to;
  s.intent = in;
  coord_->note_said(in, wm.time());
  d.say = encode_say(s);
}

}  // namespace unison
