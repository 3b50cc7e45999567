#pragma once
// Player commands as values: what a client asks the server to do in one cycle. The protocol
// library turns text into these and back; core/sim applies them; the agent's skills return them.
// Units are the protocol's: power in rcssserver power units, directions in degrees relative to
// the body (dash, kick, catch, tackle) or the neck (turn_neck moment), positions in metres in
// the player's own-side frame (move).

#include <optional>
#include <string>
#include <variant>

namespace unison {

/// One leg of a v19 bipedal dash `(dash (l P D) (r P D))`.
struct LegDash {
  double power = 0.0;
  double dir = 0.0;  ///< [deg] relative to body
  friend bool operator==(const LegDash&, const LegDash&) = default;
};

/// `(dash Power [Dir])` or bipedal `(dash (l P D) (r P D))` (rcssserver 19: either leg optional).
struct Dash {
  double power = 0.0;
  std::optional<double> dir{};    ///< [deg] relative to body; absent = 0 (and absent in text)
  std::optional<LegDash> left{};  ///< bipedal form when left or right is set
  std::optional<LegDash> right{};
  [[nodiscard]] bool bipedal() const { return left.has_value() || right.has_value(); }
  friend bool operator==(const Dash&, const Dash&) = default;
};
struct Turn {
  double moment = 0.0;  ///< [deg]
  friend bool operator==(const Turn&, const Turn&) = default;
};
struct Kick {
  double power = 0.0;
  double dir = 0.0;  ///< [deg] relative to body
  friend bool operator==(const Kick&, const Kick&) = default;
};
/// `(tackle PowerOrAngle [on|off|true|false])`: v12+ the argument is an angle [deg].
struct Tackle {
  double power_or_angle = 0.0;
  std::optional<bool> foul{};  ///< the foul flag; absent = not given
  friend bool operator==(const Tackle&, const Tackle&) = default;
};
struct Catch {
  double dir = 0.0;  ///< [deg] relative to body
  friend bool operator==(const Catch&, const Catch&) = default;
};
struct Move {
  double x = 0.0;  ///< [m] own-side frame
  double y = 0.0;
  friend bool operator==(const Move&, const Move&) = default;
};

/// The once-per-cycle body commands (rcssserver allows one of these per cycle).
using BodyCommand = std::variant<Dash, Turn, Kick, Tackle, Catch, Move>;

struct TurnNeck {
  double moment = 0.0;  ///< [deg]
  friend bool operator==(const TurnNeck&, const TurnNeck&) = default;
};

enum class ViewWidth { Narrow, Normal, Wide };
enum class ViewQuality { High, Low };

}  // namespace unison
