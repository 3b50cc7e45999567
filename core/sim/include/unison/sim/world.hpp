#pragma once
// The whole-cycle entry points of core/sim: a WorldState (ball + players + play mode + time) and
// rcssserver's cycle on it. The server steps its world with these (adding its referee and
// sensors), the agent's world model predicts with them, the mental simulation rolls them forward.
//
// A cycle, as rcssserver runs it:
//   1. commands arrive and take effect at once (apply_command; the trainer's place_* likewise);
//   2. advance(): dash effects, command flags reset, movement of every object (mode dependent:
//      nothing moves before kick-off and players' velocities are zeroed, everything moves in
//      play_on and the set plays), collisions, the held ball follows its goalie, stamina.
//   (The referee, which runs after the movement in rcssserver, is the server's, not core/sim's.)

#include <optional>
#include <span>
#include <vector>

#include "unison/sim/physics.hpp"

namespace unison::sim {

/// Parameters of a simulation: the server parameters and the player-type table (indexed by
/// PlayerState::type_id). Borrowed; must outlive every call using them.
struct SimParams {
  const ServerParams& server;
  std::span<const PlayerType> types;
  [[nodiscard]] const PlayerType& type_of(const PlayerState& p) const {
    return types[static_cast<std::size_t>(p.type_id)];
  }
};

struct WorldState {
  Cycle time = 0;         ///< rcssserver's time (does not advance before kick-off / in stoppages)
  int stoppage_time = 0;  ///< cycles of stopped time since the last time step
  PlayMode mode = PlayMode::BeforeKickOff;
  BallState ball{};
  std::vector<PlayerState> players;           ///< up to 22, in connection order
  std::optional<std::size_t> ball_catcher{};  ///< index of the goalie holding the ball (set by the referee)

  [[nodiscard]] std::optional<std::size_t> index_of(PlayerId id) const;
};

/// The commands one player sent in a cycle: at most one main command and one turn_neck
/// (rcssserver ignores later ones; apply_command enforces that too).
struct PlayerCommands {
  std::size_t player = 0;  ///< index into WorldState::players
  std::optional<BodyCommand> body{};
  std::optional<TurnNeck> turn_neck{};
};

struct CommandOutcome {
  bool taken = false;
  std::optional<KickResult> kick{};
  std::optional<TackleResult> tackle{};
  std::optional<CatchResult> catch_{};
  std::optional<MoveResult> move{};
};

/// Applies one main command of player `idx` now (as rcssserver does when it parses it).
CommandOutcome apply_command(WorldState& w, std::size_t idx, const BodyCommand& cmd, const SimParams& prm,
                             Rng& rng);
bool apply_command(WorldState& w, std::size_t idx, const TurnNeck& cmd, const SimParams& prm);

/// Runs the physics part of Stadium::step on w (after this cycle's commands).
void advance(WorldState& w, const SimParams& prm, Rng& rng);

/// One whole cycle: the given commands in order, then advance().
void step(WorldState& w, std::span<const PlayerCommands> commands, const SimParams& prm, Rng& rng);

// Trainer / referee placements (rcssserver Stadium::moveBall / movePlayer).

/// Ball to pos with velocity vel (NOT clamped to ball_speed_max), accel 0; releases a held ball.
void place_ball(WorldState& w, Vec2 pos, Vec2 vel);
/// Player to pos [global]; body and vel optional (kept otherwise, accel kept), then resolves
/// overlaps at once (movePlayer calls collisions()).
void place_player(WorldState& w, std::size_t idx, Vec2 pos, std::optional<Angle> body,
                  std::optional<Vec2> vel, const SimParams& prm, Rng& rng);
/// Resolves all overlaps in w now (Stadium::collisions()).
bool resolve_collisions(WorldState& w, const SimParams& prm, Rng& rng);

}  // namespace unison::sim
