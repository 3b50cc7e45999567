// The whole cycle: rcssserver's command handling and the physics part of Stadium::step.

#include "unison/sim/world.hpp"

#include <type_traits>

namespace unison::sim {

std::optional<std::size_t> WorldState::index_of(PlayerId id) const {
  for (std::size_t i = 0; i < players.size(); ++i)
    if (players[i].id == id) return i;
  return std::nullopt;
}

bool resolve_collisions(WorldState& w, const SimParams& prm, Rng& rng) {
  return resolve_collisions(w.players, w.ball, prm.types, prm.server, w.mode, w.ball_catcher, rng);
}

CommandOutcome apply_command(WorldState& w, std::size_t idx, const BodyCommand& cmd, const SimParams& prm,
                             Rng& rng) {
  PlayerState& p = w.players[idx];
  const PlayerType& type = prm.type_of(p);
  const ServerParams& sp = prm.server;
  CommandOutcome out;
  std::visit(
      [&](const auto& c) {
        using T = std::decay_t<decltype(c)>;
        if constexpr (std::is_same_v<T, Dash>) {
          out.taken = apply_dash(p, c, sp);
        } else if constexpr (std::is_same_v<T, Turn>) {
          out.taken = apply_turn(p, c, type, sp, rng);
        } else if constexpr (std::is_same_v<T, Kick>) {
          out.kick = apply_kick(p, w.ball, c, type, sp, w.mode, rng);
          out.taken = out.kick->taken;
          if (out.kick->kicked) w.ball_catcher.reset();  // Stadium::kickTaken releases the ball
        } else if constexpr (std::is_same_v<T, Tackle>) {
          bool opponent_can_kick = false;
          for (const PlayerState& o : w.players) {
            if (o.enabled && o.id.side != p.id.side && ball_kickable(o, w.ball, prm.type_of(o), sp)) {
              opponent_can_kick = true;
              break;
            }
          }
          out.tackle = apply_tackle(p, w.ball, c, opponent_can_kick, type, sp, w.mode, rng);
          out.taken = out.tackle->taken;
          if (out.tackle->ball_pushed) w.ball_catcher.reset();  // Stadium::tackleTaken
        } else if constexpr (std::is_same_v<T, Catch>) {
          out.catch_ = apply_catch(p, w.ball, c, type, sp, w.mode, rng);
          out.taken = out.catch_->taken;
          // Stadium::ballCaught resolves overlaps at once (before the referee reacts).
          if (out.catch_->caught) resolve_collisions(w, prm, rng);
        } else if constexpr (std::is_same_v<T, Move>) {
          const bool holds = w.ball_catcher && *w.ball_catcher == idx;
          out.move = apply_move(p, c, sp, w.mode, holds);
          out.taken = out.move->taken;
          // A before-kick-off / after-goal move resolves overlaps at once (Player::move).
          if (out.move->moved && !holds) resolve_collisions(w, prm, rng);
        }
      },
      cmd);
  return out;
}

bool apply_command(WorldState& w, std::size_t idx, const TurnNeck& cmd, const SimParams& prm) {
  return apply_turn_neck(w.players[idx], cmd, prm.server);
}

namespace {
void move_all(WorldState& w, const SimParams& prm, Rng& rng) {
  for (PlayerState& p : w.players)
    if (p.enabled) move_player(p, prm.type_of(p), prm.server, rng);
  move_ball(w.ball, prm.server, rng);
  // rcssserver behaviour: overlaps are only detected at the END of the move step, so two players
  // running at each other can pass through each other (collide_players_headon_tunnel) or be
  // pushed apart along the crossed direction (collide_players_headon_crossing).
  resolve_collisions(w, prm, rng);
  if (w.ball_catcher) {
    // The held ball stays in front of its goalie (Stadium::incMovableObjects).
    const PlayerState& g = w.players[*w.ball_catcher];
    w.ball.pos = g.pos + polar(prm.type_of(g).player_size + prm.server.ball_size, g.body.rad());
  }
}
}  // namespace

void advance(WorldState& w, const SimParams& prm, Rng& rng) {
  const ServerParams& sp = prm.server;
  for (PlayerState& p : w.players) {
    apply_dash_effect(p, prm.type_of(p), sp, rng);
    reset_command_flags(p);
    p.last = p.commanded;
    p.commanded = CycleMarkers{};
    p.collided_ball = p.collided_player = p.collided_post = false;
  }

  if (w.mode == PlayMode::BeforeKickOff) {
    // Player::turnImpl: nothing moves, velocities and accelerations are zeroed (so a dash before
    // kick-off costs stamina but never moves the player; turns work).
    for (PlayerState& p : w.players) {
      p.vel = Vec2{};
      p.accel = Vec2{};
    }
    ++w.stoppage_time;
  } else if (is_stoppage(w.mode)) {
    w.ball_catcher.reset();
    move_all(w, prm, rng);
    ++w.stoppage_time;  // the time advances only if the referee changes the mode
  } else if (w.mode != PlayMode::TimeOver) {
    move_all(w, prm, rng);
    ++w.time;
    w.stoppage_time = 0;
  } else {
    ++w.stoppage_time;
  }

  for (PlayerState& p : w.players) {
    if (!p.enabled) continue;
    update_stamina(p, prm.type_of(p), sp);
    if (p.catch_ban > 0) --p.catch_ban;  // Player::updateCapacity
  }
}

void step(WorldState& w, std::span<const PlayerCommands> commands, const SimParams& prm, Rng& rng) {
  for (const PlayerCommands& c : commands) {
    if (c.body) apply_command(w, c.player, *c.body, prm, rng);
    if (c.turn_neck) apply_command(w, c.player, *c.turn_neck, prm);
  }
  advance(w, prm, rng);
}

void place_ball(WorldState& w, Vec2 pos, Vec2 vel) {
  w.ball_catcher.reset();
  w.ball.pos = pos;
  w.ball.vel = vel;
  w.ball.accel = Vec2{};
}

void place_player(WorldState& w, std::size_t idx, Vec2 pos, std::optional<Angle> body,
                  std::optional<Vec2> vel, const SimParams& prm, Rng& rng) {
  PlayerState& p = w.players[idx];
  p.pos = pos;
  if (body) p.body = *body;
  if (vel) p.vel = *vel;
  resolve_collisions(w, prm, rng);
}

}  // namespace unison::sim
