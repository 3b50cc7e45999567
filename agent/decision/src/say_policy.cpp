#include "say_policy.hpp"

#include <algorithm>
#include <cmath>

#include "unison/decision/situation.hpp"
#include "unison/worldmodel/say_codec.hpp"

namespace unison {

std::optional<std::string> closest_ball_say(const WorldModel& wm, const DecisionParams& p) {
  // Each say reaches the 21 others as a datagram, and every other say only as a short
  // "(hear T our U)": the ball once, positions alone round-robin over the uniform numbers.
  if (!wm.self().localized) return std::nullopt;
  const auto& b = wm.ball();
  const bool good_ball = b.known && b.pos_age == 0 && b.seen_dist && *b.seen_dist < p.say_ball_dist;
  if (good_ball && closest_teammate_to(wm, b.state.pos, p.track_max_age))
    return encode_say(TeamSay{wm.self().state.pos, b.state.pos, b.state.vel});
  if (wm.time() % kMaxPlayers + 1 == wm.unum())
    return encode_say(TeamSay{wm.self().state.pos, std::nullopt, std::nullopt});
  return std::nullopt;
}

void PaperSay::stay_silent(coordination::Coordinator& coord, Cycle now) {
  coord.note_said(std::nullopt, now);
  pass_announced_.reset();
}

void PaperSay::say(const WorldModel& wm, const DecisionParams& p, coordination::Coordinator& coord,
                   const OwnPart& own, Decision& d) {
  using coordination::Task;
  // A passer speaks whenever it passes (the receiver must hear it before the kick).
  if (!wm.self().localized) return stay_silent(coord, wm.time());
  const bool handles = own.task && coordination::is_ball_handling(*own.task);
  const bool passes = own.task == Task::Pass2Player && own.partner;
  const bool challenges = own.challenge.has_value() && !handles;
  const auto& b = wm.ball();
  const bool play_on = wm.play_mode() == PlayMode::PlayOn;
  // A kick (or a tackle in play_on) this cycle: the ball it sends (coordination::ball_after_own_kick,
  // ball_after_own_tackle). A kick that plays the ball away is said at once, whatever the schedule,
  // so that the teammates learn of it one cycle later instead of when they next see the ball (the
  // receiver of a pass goes to it, the others stop believing the kicker holds it).
  std::optional<coordination::KickedBall> kicked;
  if (d.body && b.known && (play_on || coordination::our_restart(wm.play_mode(), wm.side()))) {
    if (const auto* k = std::get_if<Kick>(&*d.body)) {
      kicked =
          coordination::ball_after_own_kick(wm.self().state, b.state, *k, wm.my_type(), wm.server_params());
    } else if (const auto* tk = std::get_if<Tackle>(&*d.body);
               tk && play_on && coord.params().open_play_handoff) {
      kicked = coordination::ball_after_own_tackle(wm.self().state, b.state, *tk, wm.my_type(),
                                                   wm.server_params());
    }
  }
  const bool kicks_away = kicked && kicked->leaves;
  // The incumbent that may no longer play its ball, or is stuck, hands it over
  // (TeamDecision::release_to) at once, whatever the schedule: its receiver takes it next cycle.
  const bool releases = own.release_to && !kicked && play_on && b.known;
  // The round-robin turn (not a ball handler's slot) is skipped while a teammate holds the ball:
  // its kick is said whatever the schedule (kicks_away, a pass), and a listener hears only one
  // teammate per cycle, so a round-robin say would hide the kick from half of the team (the pass
  // receiver among them).
  // Not play_on and not our restart (their set play, a stoppage): nobody handles the ball, and
  // every cycle goes round-robin (speaks_now). Measured over 32 games (seeds 1-32): one on the
  // ball 97.51 -> 97.63%, pass-match 81.9 -> 83.6%.
  const bool ball_handled = play_on || coordination::our_restart(wm.play_mode(), wm.side());
  // (Not kept: a claimant that stops handling the ball in a round-robin cycle, where its claim
  // stands, saying so at once: 16 games, seeds 1-16, exactly one on the ball 98.24 -> 97.98%.)
  const bool rr_silent = ball_handled && !handles && !coordination::handler_slot(wm.time()) && own.mate_holds;
  if (!passes && !challenges && !kicks_away && !releases &&
      (rr_silent || !coordination::speaks_now(wm.time(), wm.unum(), handles, ball_handled)))
    return stay_silent(coord, wm.time());
  TeamSay s{wm.self().state.pos, std::nullopt, std::nullopt, coord.stuck()};
  if (kicked) {
    s.ball = kicked->said.pos;
    s.ball_vel = kicked->said.vel;
  } else if ((b.known && b.pos_age <= p.say_ball_max_age && !b.from_heard) || releases) {
    s.ball = b.state.pos;
    s.ball_vel = b.state.vel;
  }
  SayIntent in;
  // The ball leaves with a shot or a clearance (not the first kick of a two-kick plan, after which
  // the ball is still at the foot), and a tackle freezes the player: its claim ends now.
  // Unless its own view, with the ball it sent, has it chase that ball (claim_after_kick): then it
  // says that claim.
  const bool away = (d.action == Action::Shoot || d.action == Action::Clear) && (!kicked || kicked->leaves);
  const std::optional<double> chase = away && kicked && handles && coord.params().claim_after_kick
                                          ? coord.claim_after_kick(wm, kicked->said)
                                          : std::nullopt;
  // Our restart kicker's kick that leaves it: said as a pass to the teammate its view sends to the
  // ball (it may not touch the ball again before another player did). In play_on so are a shot or
  // clearance it does not chase and a tackle (it is frozen), as a handoff (TeamSay::handoff).
  const bool leaves = (away && !chase) || d.action == Action::Tackle;
  const std::optional<Unum> handoff =
      kicks_away && handles ? coord.handoff_after_kick(wm, kicked->said, leaves) : std::nullopt;
  const auto said_cost = [](double cost) {
    return static_cast<int>(std::lround(std::clamp(cost, 0.0, static_cast<double>(kSayIntentMaxCost))));
  };
  in.handling = handles && !leaves && play_on;
  if (challenges && play_on) {
    in.handling = true;
    in.cost = said_cost(*own.challenge);
  } else if (in.handling) {
    const bool holding = own.task != Task::Go2Ball && !chase;
    in.cost = holding ? 0 : said_cost(chase.value_or(own.cost.value_or(kSayIntentMaxCost)));
    if (passes) in.pass_to = own.partner;
  }
  if (handoff) in = SayIntent{true, 0, handoff};
  if (releases) in = SayIntent{true, 0, own.release_to};
  s.handoff = handoff.has_value() || releases;
  pass_announced_.reset();
  if (in.pass_to && !handoff && !releases && coordination::handler_slot(wm.time()))
    pass_announced_ = in.pass_to;
  s.intent = in;
  coord.note_said(in, wm.time());
  d.say = encode_say(s);
}

}  // namespace unison
