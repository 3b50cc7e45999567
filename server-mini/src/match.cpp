#include "unison/server/match.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <utility>

#include "unison/model/pitch.hpp"
#include "unison/server/referee.hpp"
#include "unison/sim/physics.hpp"

namespace unison::server {

Side mode_side(PlayMode m) {
  // Every sided mode's rcssserver name ends in _l or _r (kick_off_l, goal_r, back_pass_l ...).
  const std::string_view n = to_string(m);
  if (n.size() < 2 || n[n.size() - 2] != '_') return Side::Neutral;
  if (n.back() == 'l') return Side::Left;
  if (n.back() == 'r') return Side::Right;
  return Side::Neutral;
}

Match::Match(const ServerParams& sp, Rng& rng, std::vector<PlayerType> types)
    : sp_(sp), rng_(rng), types_(std::move(types)) {
  if (types_.empty()) types_.push_back(PlayerType::default_type(sp_));
}
Match::~Match() = default;

PlayerState* Match::player(PlayerId id) {
  for (auto& p : world_.players)
    if (p.id == id) return &p;
  return nullptr;
}

int Match::player_count(Side s) const {
  return static_cast<int>(std::count_if(world_.players.begin(), world_.players.end(),
                                        [s](const PlayerState& p) { return p.enabled && p.id.side == s; }));
}

PlayerState& Match::add_player(PlayerId id, bool goalie) {
  const PlayerType& type0 = types_.front();
  PlayerState p;
  p.id = id;
  p.goalie = goalie;
  p.type_id = type0.id;
  // rcssserver puts a new player outside the field: x = -3*unum for the left side, +3*unum for
  // the right, y = -37 (seen in (look) replies: ((p "TeamA" 1) -3 -37 ...)); body 0 for both.
  p.pos = Vec2{-3.0 * id.unum * side_sign(id.side), -37.0};
  p.stamina = sp_.stamina_max;
  p.effort = type0.effort_max;
  p.recovery = sp_.recover_init;
  p.capacity = sp_.stamina_capacity;
  world_.players.push_back(p);
  return world_.players.back();
}

std::optional<PlayerId> Match::ball_catcher() const {
  if (!world_.ball_catcher || *world_.ball_catcher >= world_.players.size()) return std::nullopt;
  return world_.players[*world_.ball_catcher].id;
}

std::string_view Match::fullstate_mode_name() const {
  if (world_.ball_catcher) {
    if (world_.mode == PlayMode::FreeKickLeft) return "goalie_catch_ball_l";
    if (world_.mode == PlayMode::FreeKickRight) return "goalie_catch_ball_r";
  }
  return to_string(world_.mode);
}

void Match::set_ball_catcher(PlayerId goalie) { world_.ball_catcher = world_.index_of(goalie); }

void Match::set_mode(PlayMode m) {
  world_.mode = m;
  mode_age_ = 0;
  for (auto& r : rules_) r->mode_changed(*this, m);
}

void Match::change_mode(PlayMode m) {
  events_.push_back(RefereeEvent{event_time(), event_stoppage(), std::string(to_string(m)), m, true});
  set_mode(m);
}

void Match::announce(std::string message) {
  events_.push_back(RefereeEvent{event_time(), event_stoppage(), std::move(message), std::nullopt, true});
}

void Match::place_ball(Vec2 p) { sim::place_ball(world_, p, Vec2{}); }

void Match::award_goal(Side side) {
  auto& t = team(side);
  ++t.score;
  announce(fmt::format("goal_{}_{}", side_char(side), t.score));
  // The after-goal mode itself is not heard (only goal_l_N), but the game log records it.
  const PlayMode m = sided(PlayMode::AfterGoalLeft, side);
  events_.push_back(RefereeEvent{event_time(), event_stoppage(), std::string(to_string(m)), m, false});
  set_mode(m);
  world_.ball.vel = Vec2{};
  world_.ball.accel = Vec2{};
  last_toucher_.reset();
}

void Match::clear_players_from_ball(Side side, double radius, bool indirect) {
  const Vec2 ball = world_.ball.pos;
  const double max_x = Pitch::kHalfLength + Pitch::kMargin;
  const double max_y = Pitch::kHalfWidth + Pitch::kMargin;
  const bool ball_at_corner = std::fabs(ball.x) > max_x - radius && std::fabs(ball.y) > max_y - radius;
  // Mirrors a point through the ball (rcssserver rotates the offset by pi).
  auto mirror = [&](Vec2 q) { return ball - (q - ball); };
  // rcssserver repeats the clearance (with collisions in between) at most 10 times.
  for (int loop = 0; loop < 10; ++loop) {
    bool moved = false;
    for (auto& p : world_.players) {
      if (!p.enabled || (side != Side::Neutral && p.id.side != side)) continue;
      // A defender may stand on its goal line during an indirect free kick.
      if (indirect && std::fabs(p.pos.x) >= Pitch::kHalfLength) continue;
      const double size = types_[static_cast<std::size_t>(p.type_id)].player_size;
      const double r = radius + size;
      Vec2 d = p.pos - ball;
      const double len = d.length();
      if (len >= r) continue;
      // The nearest point of a slightly larger circle, so the player ends strictly outside.
      const double out = r + 1.0e-5;
      d = len < 1e-9 ? Vec2{-static_cast<double>(side_sign(p.id.side)), 0.0} : d * (1.0 / len);
      Vec2 q = ball + d * out;
      if (ball_at_corner && std::fabs(q.x) > Pitch::kHalfLength && std::fabs(q.y) > Pitch::kHalfWidth)
        q = mirror(q);
      if (indirect && std::fabs(q.x) > Pitch::kHalfLength) {
        // Projected along the push direction onto the goal line.
        const double tangent = (q.y - ball.y) / (q.x - ball.x);
        q.x = Pitch::kHalfLength * (q.x > 0.0 ? 1.0 : -1.0);
        q.y = ball.y + tangent * (q.x - ball.x);
      }
      if (std::fabs(q.x) > max_x) {
        const double theta = std::acos(std::clamp((max_x - std::fabs(ball.x)) / r, -1.0, 1.0));
        const double dy = std::fabs(r * std::sin(theta));
        q.x = q.x < 0.0 ? -max_x : max_x;
        q.y = ball.y + (q.y < ball.y ? -dy - 1.0e-5 : dy + 1.0e-5);
      }
      if (std::fabs(q.y) > max_y) {
        const double theta = std::acos(std::clamp((max_y - std::fabs(ball.y)) / r, -1.0, 1.0));
        const double dx = std::fabs(r * std::sin(theta));
        q.x = ball.x + (q.x < ball.x ? -dx - 1.0e-5 : dx + 1.0e-5);
        q.y = q.y < 0.0 ? -max_y : max_y;
      }
      if (std::fabs(q.x) > max_x || std::fabs(q.y) > max_y) q = mirror(q);
      p.pos = q;  // Player::place keeps velocity and body
      moved = true;
    }
    if (!moved) break;
    resolve_collisions();
  }
}

void Match::place_players_in_field() {
  const Rect fld = Pitch::field_with_margin();
  for (auto& p : world_.players)
    if (p.enabled && !fld.contains(p.pos)) p.pos = fld.clamp(p.pos);
}

void Match::place_players_in_own_half(Side kicking_side) {
  const double size = sp_.player_size;
  const double r = Pitch::kCenterCircleR + size;
  for (auto& p : world_.players) {
    if (!p.enabled) continue;
    const double s = side_sign(p.id.side);
    // Own half: x*s <= -player_size (left players at x <= -0.3, right ones at x >= 0.3).
    if (p.pos.x * s > -size) p.pos.x = -size * s;
    if (p.id.side != kicking_side) {
      const double len = p.pos.length();
      if (len < r) {
        const Vec2 dir = len < 1e-9 ? Vec2{-s, 0.0} : p.pos * (1.0 / len);
        p.pos = dir * r;
      }
    }
    p.vel = Vec2{};
  }
}

void Match::kick_off(Side side) {
  place_ball(Vec2{0.0, 0.0});
  place_players_in_own_half(side);
  last_toucher_.reset();
  change_mode(sided(PlayMode::KickOffLeft, side));
}

void Match::recover_all_players() {
  for (auto& p : world_.players) {
    if (!p.enabled) continue;
    const int last = static_cast<int>(types_.size()) - 1;
    sim::recover_all(p, types_[static_cast<std::size_t>(std::clamp<int>(p.type_id, 0, last))], sp_);
  }
  ++recoveries_;
}

void Match::start_half_kick_off(Side side) {
  // Stadium::kickOff recovers the players at the start of every normal half (time 0 and
  // half_time), not in extra time; without it a team spent by the first half (stamina capacity
  // 0) plays the whole second half on its recovery-less stamina.
  const int normal = sp_.half_time_cycles() * sp_.nr_normal_halfs;
  if (sp_.nr_normal_halfs >= 0 && time() < normal) recover_all_players();
  kick_off(side);
}

void Match::begin_next_half() {
  ++half_;
  kick_off_side_ = opposite(kick_off_side_);
  place_ball(Vec2{0.0, 0.0});
  last_toucher_.reset();
  change_mode(PlayMode::BeforeKickOff);
  place_players_in_own_half(kick_off_side_);
  // Stadium::callHalfTime: the first extra half restores every player's stamina capacity.
  if (half_ == sp_.nr_normal_halfs + 1)
    for (auto& p : world_.players)
      if (p.enabled) p.capacity = sp_.stamina_capacity;
}

void Match::kick_taken(const PlayerState& kicker, double accel_r) {
  last_toucher_ = kicker.id;
  for (auto& r : rules_) r->kick_taken(*this, kicker, accel_r);
}

void Match::tackle_taken(const PlayerState& tackler, double accel_r, bool foul) {
  last_toucher_ = tackler.id;
  for (auto& r : rules_) r->tackle_taken(*this, tackler, accel_r, foul);
}

void Match::kick_failed(const PlayerState& kicker) {
  for (auto& r : rules_) r->kick_failed(*this, kicker);
}

void Match::ball_touched(const PlayerState& p) {
  last_toucher_ = p.id;
  for (auto& r : rules_) r->ball_touched(*this, p);
}

void Match::ball_caught(const PlayerState& goalie) {
  // Rules may move players (a copy keeps the catcher's identity stable).
  const PlayerState g = goalie;
  if (!is_penalty_mode(world_.mode)) announce(fmt::format("goalie_catch_ball_{}", side_char(g.id.side)));
  last_toucher_ = g.id;
  for (auto& r : rules_) r->ball_touched(*this, g);
  for (auto& r : rules_) r->ball_caught(*this, g);
  // Only a catch that ends in the goalie's free kick holds the ball.
  if (world_.mode == PlayMode::FreeKickLeft || world_.mode == PlayMode::FreeKickRight) set_ball_catcher(g.id);
}

void Match::ball_punched(const PlayerState& goalie) {
  const PlayerState g = goalie;
  last_toucher_ = g.id;
  for (auto& r : rules_) r->ball_touched(*this, g);
  for (auto& r : rules_) r->ball_punched(*this, g);
}

namespace {
bool names_a_slot(PlayerId id) { return id.side != Side::Neutral && id.unum >= 1 && id.unum <= kMaxPlayers; }
}  // namespace

Match::PlayerRecord* Match::record(PlayerId id) {
  return const_cast<PlayerRecord*>(std::as_const(*this).record(id));
}

const Match::PlayerRecord* Match::record(PlayerId id) const {
  return names_a_slot(id) ? &records_[id.side == Side::Left ? 0 : 1][static_cast<std::size_t>(id.unum)]
                          : nullptr;
}

void Match::player_dashed(const PlayerState& p) {
  if (PlayerRecord* r = record(p.id)) r->last_dash = steps_;
  for (auto& r : rules_) r->player_dashed(*this, p);
}

bool Match::dashed(PlayerId id) const {
  const PlayerRecord* r = record(id);
  return r && r->last_dash && *r->last_dash >= steps_ - 1;
}

sim::CommandOutcome Match::apply_command(PlayerId id, const BodyCommand& cmd) {
  const auto idx = world_.index_of(id);
  if (!idx) return {};
  const sim::CommandOutcome out = sim::apply_command(world_, *idx, cmd, sim_params(), rng_);
  const PlayerState p = world_.players[*idx];  // a copy: the rules may move the player
  if (out.kick) {
    if (out.kick->kicked)
      kick_taken(p, out.kick->accel.length());
    else if (out.kick->taken && sim::ball_kicks_allowed(world_.mode))
      kick_failed(p);  // not kickable
  }
  if (out.tackle) {
    if (out.tackle->ball_pushed)
      tackle_taken(p, out.tackle->accel.length(), out.tackle->foul);
    else if (out.tackle->taken && !out.tackle->success)
      kick_failed(p);
  }
  if (out.catch_ && out.catch_->caught) ball_caught(p);
  if (out.catch_ && out.catch_->punched) ball_punched(p);
  if (out.taken && std::holds_alternative<Dash>(cmd)) player_dashed(p);
  return out;
}

bool Match::apply_command(PlayerId id, const TurnNeck& cmd) {
  const auto idx = world_.index_of(id);
  return idx && sim::apply_command(world_, *idx, cmd, sim_params());
}

void Match::resolve_collisions() { sim::resolve_collisions(world_, sim_params(), rng_); }

void Match::disable_player(PlayerId id) {
  if (PlayerState* p = player(id)) p->enabled = false;
}

Discipline Match::discipline(PlayerId id) const {
  const PlayerRecord* r = record(id);
  return r ? r->discipline : Discipline{};
}

void Match::count_foul(PlayerId id) {
  const PlayerState* p = player(id);
  if (p && p->enabled) ++record(id)->discipline.fouls;
}

void Match::yellow_card(PlayerId id) {
  const PlayerState* p = player(id);
  if (!p || !p->enabled) return;
  announce(fmt::format("yellow_card_{}_{}", side_char(id.side), id.unum));
  Discipline& d = record(id)->discipline;
  if (d.cards == 1) {
    // The second yellow: both messages, then the red card's effect (Player::yellowCard).
    announce(fmt::format("red_card_{}_{}", side_char(id.side), id.unum));
    d.cards = 2;
    discard_player(id);
  } else {
    d.cards = 1;
  }
}

void Match::red_card(PlayerId id) {
  const PlayerState* p = player(id);
  if (!p || !p->enabled) return;
  announce(fmt::format("red_card_{}_{}", side_char(id.side), id.unum));
  record(id)->discipline.cards = 2;
  discard_player(id);
}

void Match::discard_player(PlayerId id) {
  PlayerState* p = player(id);
  if (!p || !p->enabled) return;
  if (ball_catcher() == id) clear_ball_catcher();
  // Player::disable: off the field where rcssserver parks players, at rest.
  p->enabled = false;
  p->pos = Vec2{-3.0 * id.unum * side_sign(id.side), -Pitch::kHalfWidth - 3.0};
  p->vel = Vec2{};
  p->accel = Vec2{};
  Discipline& d = record(id)->discipline;
  d.discarded = !d.discarded;  // rcssserver toggles the DISCARD bit
}

bool Match::foul_charged_shown(PlayerId id) const {
  return std::find(foul_shown_.begin(), foul_shown_.end(), id) != foul_shown_.end();
}

void Match::clear_cards(PlayerId id) {
  if (PlayerRecord* r = record(id)) r->discipline.cards = 0;
}

void Match::step() {
  prev_ball_pos_ = world_.ball.pos;
  const PlayMode before = world_.mode;
  const bool over = before == PlayMode::TimeOver;
  const std::pair<Cycle, int> clock{world_.time, world_.stoppage_time};
  foul_shown_.clear();
  for (const PlayerState& p : world_.players)
    if (p.foul_cycles > 0) foul_shown_.push_back(p.id);
  sim::advance(world_, sim_params(), rng_);
  if (!over) ++mode_age_;
  // rcssserver reports the collisions of the movement before it advances the clock.
  event_clock_ = clock;
  for (std::size_t i = 0; i < world_.players.size(); ++i) {
    const PlayerState p = world_.players[i];
    if (p.enabled && p.collided_ball) ball_touched(p);
  }
  event_clock_.reset();
  run_referees();
  ++steps_;
  // Stadium::step: the clock stands during a stoppage and moves on in the step that ends it.
  if (is_stoppage(before) && world_.mode != before) {
    ++world_.time;
    world_.stoppage_time = 0;
  }
}

void Match::run_referees() {
  for (auto& r : rules_) r->analyse(*this);
}

void Match::add_rule(std::unique_ptr<RefereeRule> rule) { rules_.push_back(std::move(rule)); }

void Match::add_default_rules() {
  // rcssserver registers TimeRef, BallStuckRef, OffsideRef, FreeKickRef, TouchRef, CatchRef,
  // FoulRef, (IllegalDefenseRef,) KeepawayRef, PenaltyRef (the auto-mode kick-off runs right after the step
  // there).
  add_rule(std::make_unique<TimeRule>());
  add_rule(std::make_unique<AutoKickOffRule>());
  add_rule(std::make_unique<DropBallRule>());
  add_rule(std::make_unique<OffsideRule>());
  add_rule(std::make_unique<StoppageRule>());
  add_rule(std::make_unique<SetPlayRule>());
  add_rule(std::make_unique<GoalRule>());
  add_rule(std::make_unique<OutOfFieldRule>());
  add_rule(std::make_unique<CatchRule>());
  add_rule(std::make_unique<FoulRule>());
  add_rule(std::make_unique<PenaltyRule>());
}

std::vector<RefereeEvent> Match::take_events() {
  std::vector<RefereeEvent> out;
  out.swap(events_);
  return out;
}

}  // namespace unison::server
