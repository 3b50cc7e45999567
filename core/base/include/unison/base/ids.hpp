#pragma once
// Identities used everywhere: which side, which player, which cycle.

#include <cstdint>
#include <optional>
#include <string_view>

namespace unison {

/// Simulation time in cycles (rcssserver's "time"; 100 ms per cycle by default).
using Cycle = std::int32_t;

/// Uniform number 1..11 (rcssserver's unum).
using Unum = std::int32_t;
inline constexpr Unum kMaxPlayers = 11;

/// The side a team plays on; Neutral is rcssserver's NEUTRAL (no side, e.g. the referee).
enum class Side : std::int8_t { Left = 1, Neutral = 0, Right = -1 };

/// +1 for Left, -1 for Right: multiplies x/y to turn own-side coordinates into global ones.
constexpr int side_sign(Side s) { return static_cast<int>(s); }
constexpr Side opposite(Side s) { return static_cast<Side>(-static_cast<int>(s)); }
/// The protocol letter: 'l', 'r' or 'n'.
constexpr char side_char(Side s) { return s == Side::Left ? 'l' : s == Side::Right ? 'r' : 'n'; }
constexpr std::optional<Side> side_from_char(char c) {
  if (c == 'l') return Side::Left;
  if (c == 'r') return Side::Right;
  if (c == 'n') return Side::Neutral;
  return std::nullopt;
}

/// A player of a match: side and uniform number.
struct PlayerId {
  Side side = Side::Neutral;
  Unum unum = 0;
  friend bool operator==(const PlayerId&, const PlayerId&) = default;
  friend auto operator<=>(const PlayerId&, const PlayerId&) = default;
};

}  // namespace unison
