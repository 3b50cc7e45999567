#pragma once
// Scene: a constructed match situation and one player's decision in it, for the Brain tests.
//
// The situation is laid out on a server::Match (global frame, metres) with the server's referee
// rules and noise-free physics (ZeroNoiseRng). The observing player's WorldModel is fed the
// server's own sensor messages (server/sensors.hpp: sense_body and see, the referee's
// announcements as hears), so the Brain decides from beliefs built as in a game: the observer
// looks around for a few cycles (neck to both sides with the wide view) while the others stand and
// the ball rolls into the state the scene gives for the decision cycle. A decided kick can then be
// played on the Match and its ball followed with core/sim.
//
// Tests assert through the helpers at the end (task_of, action_of, is_kick, ...): a change of the
// Decision's representation changes only them.

#include <gtest/gtest.h>

#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "unison/base/rng.hpp"
#include "unison/decision/brain.hpp"
#include "unison/formation/formation.hpp"
#include "unison/model/pitch.hpp"
#include "unison/server/match.hpp"
#include "unison/server/sensors.hpp"
#include "unison/sim/closed_form.hpp"
#include "unison/sim/physics.hpp"
#include "unison/test_support/formations.hpp"
#include "unison/worldmodel/say_codec.hpp"
#include "unison/worldmodel/world_model.hpp"

namespace unison::decision_test {

inline const FormationSet& formations() { return test_support::shipped_formations(); }

/// A Brain of `strategy`; the Paper one with the trained models of learning/models.
inline Brain make_brain(Strategy strategy) {
  Brain b(formations(), strategy);
  if (strategy == Strategy::Paper) {
    auto c = make_coordinator(formations(), std::string(UNISON_SOURCE_DIR) + "/learning/models");
    if (!c) throw std::runtime_error(c.error().to_string());
    b.set_coordinator(std::move(*c));
  }
  return b;
}

/// Where a ball kicked on the Match goes (noise-free, no further touches).
struct BallPath {
  BallState after_kick{};  ///< the ball one step after the kick [m, m/cycle, global]
  [[nodiscard]] double speed() const { return after_kick.vel.length(); }
  /// Position after n more cycles [m, global].
  [[nodiscard]] Vec2 after(int n) const {
    return sim::ball_position_after(after_kick, n, ServerParams{}.ball_decay);
  }
  /// Where it comes to rest (the limit of the decaying steps) [m, global].
  [[nodiscard]] Vec2 rest() const {
    return after_kick.pos + after_kick.vel * (1.0 / (1.0 - ServerParams{}.ball_decay));
  }
  /// It crosses a touch or goal line before it stops.
  [[nodiscard]] bool leaves_field() const { return !Pitch::field().contains(rest()); }
};

/// A closed loop's decisions (the observer's commands played on the Match each cycle).
struct Play {
  std::vector<Decision> decisions;
  std::optional<BallPath> kicked{};  ///< the ball once the observer kicked it out of its reach
  [[nodiscard]] const Decision& last() const { return decisions.back(); }
};

class Scene {
 public:
  Scene& we_play(Side s) {
    us_ = s;
    return *this;
  }
  Scene& mode(PlayMode m) {
    mode_ = m;
    return *this;
  }
  /// A teammate (or the observer) at `pos` [global] with its body to `body_deg` [global].
  Scene& mate(Unum u, Vec2 pos, double body_deg = 0.0) { return add(us_, u, false, pos, body_deg); }
  Scene& our_goalie(Vec2 pos, double body_deg = 0.0) { return add(us_, 1, true, pos, body_deg); }
  Scene& opp(Unum u, Vec2 pos, double body_deg = 180.0) {
    return add(opposite(us_), u, false, pos, body_deg);
  }
  /// The ball in the decision cycle [m, m/cycle, global].
  Scene& ball(Vec2 pos, Vec2 vel = {}) {
    ball_ = BallState{pos, vel, {}};
    return *this;
  }
  /// The teammates say their positions, one a cycle by uniform number (the round-robin of a team's
  /// says; a listener hears one teammate a cycle), so that the observer's teammates stay fresh.
  Scene& mates_say_positions() {
    mates_talk_ = true;
    return *this;
  }
  /// The observer tackled just before the scene: still frozen for `cycles` cycles in the decision
  /// cycle (tackle_cycles counting down).
  Scene& observer_tackled(int cycles) {
    frozen_cycles_ = cycles;
    return *this;
  }
  /// The observer does not look around: it sees only its view cone ahead.
  Scene& no_look_around() {
    look_around_ = false;
    return *this;
  }

  /// `who`'s decision in the scene's decision cycle, after it looked around. Every decide() and
  /// play() lays the scene out afresh, so one scene can be decided from several viewpoints.
  Decision decide(Unum who, Strategy strategy) {
    Brain brain = make_brain(strategy);
    watch(who);
    return brain.decide(*wm_);
  }

  /// The closed loop from the decision cycle: `who` decides and its commands are played on the
  /// Match, for at most `cycles` cycles or until it kicked the ball out of its kickable area.
  Play play(Unum who, Strategy strategy, int cycles) {
    Brain brain = make_brain(strategy);
    watch(who);
    const PlayerId id{us_, who};
    Play out;
    for (int i = 0; i < cycles; ++i) {
      out.decisions.push_back(brain.decide(*wm_));
      const Decision& d = out.decisions.back();
      bool kicked = false;
      if (d.body) {
        const auto r = match_->apply_command(id, *d.body);
        kicked = r.kick && r.kick->kicked;
      }
      if (d.neck) match_->apply_command(id, *d.neck);
      brain.note_sent(*wm_, d.body);
      wm_->on_commands_sent(d.body, d.neck);
      step_and_sense(id, std::nullopt);
      const PlayerState& me = *match_->player(id);
      if (kicked &&
          !sim::ball_kickable(me, match_->ball(), match_->player_types().front(), match_->params())) {
        out.kicked = BallPath{match_->ball()};
        break;
      }
    }
    return out;
  }

  // ---- after decide() or play(): the Match as it stands then
  /// The outcome of `who`'s catch on the Match.
  std::optional<sim::CatchResult> catch_on_match(Unum who, const BodyCommand& cmd) {
    return match_->apply_command(PlayerId{us_, who}, cmd).catch_;
  }
  [[nodiscard]] const WorldModel& world() const { return *wm_; }
  /// The true state of one of our players on the Match.
  [[nodiscard]] const PlayerState& truth(Unum u) { return *match_->player(PlayerId{us_, u}); }

 private:
  struct Person {
    PlayerId id;
    bool goalie;
    Vec2 pos;
    double body_deg;
  };
  static constexpr int kLookCycles = 3;  ///< necks +90, -90, 0: the wide view covers all around

  Scene& add(Side side, Unum u, bool goalie, Vec2 pos, double body_deg) {
    people_.push_back({PlayerId{side, u}, goalie, pos, body_deg});
    return *this;
  }

  /// The referee's announcements since the last call, heard by the observer.
  void hear_referee() {
    for (const server::RefereeEvent& e : match_->take_events()) {
      if (!e.heard) continue;
      protocol::Hear h;
      h.time = e.time;
      h.from = protocol::Hear::From::Referee;
      h.message = e.message;
      h.quoted = false;
      wm_->on_hear(h);
    }
  }

  /// One step of the Match, then the observer's sense_body, hears and see (neck set to `neck_deg`).
  void step_and_sense(PlayerId id, std::optional<double> neck_deg) {
    match_->step();
    PlayerState& me = *match_->player(id);
    if (neck_deg) me.neck = Angle::deg(*neck_deg);
    wm_->on_sense_body(server::make_sense_body(*match_, me, sensors_));
    hear_referee();
    if (mates_talk_) hear_round_robin_mate(me);
    wm_->on_see(server::make_see(*match_, me, sensors_, see_rng_));
  }

  void hear_round_robin_mate(const PlayerState& me) {
    const PlayerState* speaker =
        match_->player(PlayerId{us_, static_cast<Unum>(match_->time() % kMaxPlayers + 1)});
    if (!speaker || speaker->id == me.id) return;
    protocol::Hear h;
    h.time = match_->time();
    h.from = protocol::Hear::From::Teammate;
    h.unum = speaker->id.unum;
    h.dir = server::hear_direction(me, speaker->pos);
    h.message = encode_say(TeamSay{speaker->pos, std::nullopt, std::nullopt});
    wm_->on_hear(h);
  }

  /// Lays the scene out kLookCycles before its decision cycle (the ball stepped back with the
  /// free-ball model) and lets `who` look around until the decision cycle.
  void watch(Unum who) {
    match_ = std::make_unique<server::Match>(ServerParams{}, physics_rng_);
    match_->add_default_rules();
    match_->team(us_).name = "Unison";
    match_->team(opposite(us_)).name = "Opponent";
    const PlayerId id{us_, who};
    bool found = false;
    for (const Person& p : people_) {
      PlayerState& s = match_->add_player(p.id, p.goalie);
      s.pos = p.pos;
      s.body = Angle::deg(p.body_deg);
      found = found || p.id == id;
    }
    if (!found) throw std::logic_error("the observer is not in the scene");
    if (frozen_cycles_ > 0) match_->player(id)->tackle_cycles = frozen_cycles_ + kLookCycles;
    BallState b = ball_;
    for (int i = 0; i < kLookCycles; ++i) {
      b.vel = b.vel * (1.0 / match_->params().ball_decay);
      b.pos = b.pos - b.vel;
    }
    match_->ball() = b;
    match_->change_mode(mode_);
    WorldModelConfig cfg;
    cfg.protocol_version = sensors_.version;
    wm_ = std::make_unique<WorldModel>(cfg);
    wm_->set_team_name("Unison");
    wm_->set_server_params(match_->params());
    wm_->set_player_type(match_->player_types().front());
    bool goalie = false;
    for (const Person& p : people_) goalie = goalie || (p.id == id && p.goalie);
    wm_->set_identity(us_, who, goalie);
    hear_referee();
    const double necks[kLookCycles] = {90.0, -90.0, 0.0};
    for (double neck : necks) step_and_sense(id, look_around_ ? neck : 0.0);
  }

  ZeroNoiseRng physics_rng_;
  SeededRng see_rng_{17};
  server::SensorState sensors_ = [] {
    server::SensorState s;
    s.version = 18;
    s.synch_see = true;
    s.width = ViewWidth::Wide;
    return s;
  }();
  std::unique_ptr<server::Match> match_;
  std::unique_ptr<WorldModel> wm_;
  Side us_ = Side::Left;
  PlayMode mode_ = PlayMode::PlayOn;
  std::vector<Person> people_;
  BallState ball_{};
  bool look_around_ = true;
  bool mates_talk_ = false;
  int frozen_cycles_ = 0;
};

// ---- what a decision is: the one place that knows Decision's representation

/// The paper's task name ("go2ball", "goalie", "set_play", ...).
inline std::string task_of(const Decision& d) {
  return d.task ? std::string(coordination::task_name(*d.task)) : std::string();
}
/// The skill-level action name ("catch", "pass", "move", "setplay_pass", ...).
inline std::string action_of(const Decision& d) { return std::string(action_name(d.action)); }

/// The action is `action`, in open play or as our set play's ("setplay_pass" is "pass").
inline bool does(const Decision& d, std::string_view action) {
  std::string_view a = action_name(d.action);
  if (a.rfind("setplay_", 0) == 0) a.remove_prefix(8);
  return a == action;
}
/// The receiver the decision's say announces (a passer tells its receiver before the kick).
inline std::optional<Unum> said_pass_to(const Decision& d) {
  if (!d.say) return std::nullopt;
  const auto s = decode_say(*d.say);
  return s && s->intent ? s->intent->pass_to : std::nullopt;
}

template <class Command>
const Command* body_as(const Decision& d) {
  return d.body ? std::get_if<Command>(&*d.body) : nullptr;
}
inline bool is_kick(const Decision& d) { return body_as<Kick>(d) != nullptr; }
inline bool is_catch(const Decision& d) { return body_as<Catch>(d) != nullptr; }
inline bool is_move(const Decision& d) { return body_as<Move>(d) != nullptr; }
inline bool is_turn(const Decision& d) { return body_as<Turn>(d) != nullptr; }
inline bool is_dash(const Decision& d) { return body_as<Dash>(d) != nullptr; }
inline bool is_tackle(const Decision& d) { return body_as<Tackle>(d) != nullptr; }

}  // namespace unison::decision_test
