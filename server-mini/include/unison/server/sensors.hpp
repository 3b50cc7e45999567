#pragma once
// The player sensors (rcssserver bodysender.cpp, visualsenderplayer.cpp, fullstatesender.cpp,
// audio.cpp): what one connected player perceives of a Match, as core/protocol message values
// (to_string of which gives the text rcssserver 19 sends).
//
// Frame: the Match is in the global frame; every relative direction here is relative to the
// observer's head (body + neck) in degrees, rounded to integers (rcssserver Rad2IDegRound).

#include <optional>
#include <span>
#include <vector>

#include "unison/base/ids.hpp"
#include "unison/base/rng.hpp"
#include "unison/model/commands.hpp"
#include "unison/protocol/server_messages.hpp"
#include "unison/server/match.hpp"

namespace unison::server {

/// The per-client sensor state the server keeps beside the physics (rcssserver Player fields
/// that are not physics: view mode, focus point, arm, attention, counters).
struct SensorState {
  int version = 18;  ///< protocol version of the client
  ViewWidth width = ViewWidth::Normal;
  ViewQuality quality = ViewQuality::High;
  bool synch_see = false;               ///< v18+ clients are switched to synch_see by the server
  bool gaussian = false;                ///< (gaussian_see) received: rcssserver 19 Gaussian observation noise
  double focus_dist = 0.0;              ///< [m] v18 focus point distance from the head, in [0, 40]
  double focus_dir = 0.0;               ///< [deg] relative to the head, within +-view_width/2
  std::optional<PlayerId> attention{};  ///< attentionto target
  // arm (pointto): target in global frame while pointing
  std::optional<Vec2> point_target{};
  int arm_movable = 0;  ///< [cycles] until the arm may move again (point_to_ban)
  int arm_expires = 0;  ///< [cycles] until pointing stops (point_to_duration)
  // counters that core/sim does not keep
  int say = 0, change_view = 0, change_focus = 0, pointto = 0, attentionto = 0;
};

/// View cone width [deg]: v18+ synch_see narrow 60 / normal 120 / wide 180; older clients in
/// asynchronous mode 45 / 90 / 180 (player.cpp change_view / synch_see).
double view_width_deg(const SensorState& s);
/// In synch_see mode a see is sent every 1/2/3 steps for narrow/normal/wide (SPEC §0.1).
int see_interval_steps(ViewWidth w);

/// rcssserver's Quantize(v, q) = rint(v/q)*q.
double quantize(double v, double q);
/// rcssserver's distance quantization: Quantize(exp(Quantize(log(d + EPS), qstep)), 0.1).
double quantize_dist(double d, double qstep);

/// (sense_body T ...) for player `p` (all v18/v19 fields; v13+ capacity, v14+ foul, v18+ focus).
protocol::SenseBody make_sense_body(const Match& m, const PlayerState& p, const SensorState& s);

/// A player whose arm points (pointto, for point_to_duration cycles): its target [global].
struct PointingArm {
  PlayerId who{};
  Vec2 target{};
};

/// (see T ...): flags, goals, lines, ball and players as `p` sees them with view state `s`.
/// `rng` draws the identity-by-distance coin flips, the v19 Gaussian noise and the noise of the
/// seen arm directions of the players in `arms`.
protocol::See make_see(const Match& m, const PlayerState& p, const SensorState& s, Rng& rng,
                       std::span<const PointingArm> arms = {});

/// (fullstate T ...) (always global coordinates, also for right-side players; SPEC §0.1), with
/// the arm target (distance, direction [rad] relative to the head) of the players in `arms`.
protocol::Fullstate make_fullstate(const Match& m, const PlayerState& p, const SensorState& s,
                                   std::span<const PointingArm> arms = {});

/// Direction [deg, int] of `from_pos` as heard by a listener at `listener`: relative to the
/// listener's body, truncated toward zero (rcssserver Rad2IDeg(angleFromBody)).
double hear_direction(const PlayerState& listener, Vec2 from_pos);

}  // namespace unison::server
