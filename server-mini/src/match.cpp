#include "unison/server/match.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <cmath>

#include "unison/model/pitch.hpp"
#include "unison/server/referee.hpp"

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

void Match::set_mode(PlayMode m) {
  world_.mode = m;
  mode_age_ = 0;
  for (auto& r : rules_) r->mode_changed(*this, m);
}

void Match::change_mode(PlayMode m) {
  events_.push_back(RefereeEvent{time(), stoppage(), std::string(to_string(m)), m, true});
  set_mode(m);
}

void Match::announce(std::string message) {
  events_.push_back(RefereeEvent{time(), stoppage(), std::move(message), std::nullopt, true});
}

void Match::place_ball(Vec2 p) {
  sim::place_ball(world_, p, Vec2{});
}

void Match::award_goal(Side side) {
  auto& t = team(side);
  ++t.score;
  announce(fmt::format("goal_{}_{}", side_char(side), t.score));
  // The after-goal mode itself is not heard (only goal_l_N), but the game log records it.
  const PlayMode m = sided(PlayMode::AfterGoalLeft, side);
  events_.push_back(RefereeEvent{time(), stoppage(), std::string(to_string(m)), m, false});
  set_mode(m);
  world_.ball.vel = Vec2{};
  world_.ball.accel = Vec2{};
  last_toucher_.reset();
}

void Match::clear_players_from_ball(Side side, double radius) {
  const double r = radius + sp_.player_size;
  for (auto& p : world_.players) {
    if (!p.enabled || p.id.side != side) continue;
    Vec2 d = p.pos - world_.ball.pos;
    const double len = d.length();
    if (len >= r) continue;
    d = len < 1e-9 ? Vec2{-static_cast<double>(side_sign(side)), 0.0} : d * (1.0 / len);
    p.pos = world_.ball.pos + d * r;
  }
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

void Match::begin_next_half() {
  ++half_;
  kick_off_side_ = opposite(kick_off_side_);
  place_ball(Vec2{0.0, 0.0});
  last_toucher_.reset();
  change_mode(PlayMode::BeforeKickOff);
  place_players_in_own_half(kick_off_side_);
}

void Match::kick_taken(const PlayerState& kicker) {
  last_toucher_ = kicker.id;
  for (auto& r : rules_) r->kick_taken(*this, kicker);
}

void Match::ball_touched(const PlayerState& p) {
  last_toucher_ = p.id;
  for (auto& r : rules_) r->ball_touched(*this, p);
}

void Match::ball_caught(const PlayerState& goalie) {
  last_toucher_ = goalie.id;
  for (auto& r : rules_) r->ball_caught(*this, goalie);
}

void Match::player_dashed(const PlayerState& p) {
  for (auto& r : rules_) r->player_dashed(*this, p);
}

sim::CommandOutcome Match::apply_command(PlayerId id, const BodyCommand& cmd) {
  const auto idx = world_.index_of(id);
  if (!idx) return {};
  const sim::CommandOutcome out = sim::apply_command(world_, *idx, cmd, sim_params(), rng_);
  const PlayerState& p = world_.players[*idx];
  if (out.kick && out.kick->kicked) kick_taken(p);
  if (out.tackle && out.tackle->success) kick_taken(p);
  if (out.catch_ && out.catch_->caught) ball_caught(p);
  if (out.catch_ && out.catch_->punched) ball_touched(p);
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

void Match::step() {
  prev_ball_pos_ = world_.ball.pos;
  const bool over = world_.mode == PlayMode::TimeOver;
  sim::advance(world_, sim_params(), rng_);
  if (!over) ++mode_age_;
  for (const auto& p : world_.players)
    if (p.enabled && p.collided_ball) ball_touched(p);
  run_referees();
}

void Match::run_referees() {
  for (auto& r : rules_) r->analyse(*this);
}

void Match::add_rule(std::unique_ptr<RefereeRule> rule) { rules_.push_back(std::move(rule)); }

void Match::add_default_rules() {
  add_rule(std::make_unique<TimeRule>());
  add_rule(std::make_unique<AutoKickOffRule>());
  add_rule(std::make_unique<DropBallRule>());
  add_rule(std::make_unique<StoppageRule>());
  add_rule(std::make_unique<SetPlayRule>());
  add_rule(std::make_unique<GoalRule>());
  add_rule(std::make_unique<OutOfFieldRule>());
}

std::vector<RefereeEvent> Match::take_events() {
  std::vector<RefereeEvent> out;
  out.swap(events_);
  return out;
}

}  // namespace unison::server
