#pragma once
// The team's say message: what a player tells its teammates each time it speaks, packed into
// rcssserver's 10-character say limit (say_msg_size) with the legal say characters.
//
// Layout (header letter + mixed-radix number in base 71 over "0-9a-zA-Z-.+*/?<>_", no space or
// parentheses so that the message survives any hear form):
//   'u' + 8 chars: ball position (0.2 m grid), ball velocity (0.1 m/cycle grid), sender position
//   'v' + 3 chars: sender position only (the sender does not know where the ball is)
//   'U' / 'V': the same two layouts from a sender that believes itself stuck (coordination: the
//   paper's stuck robot "is posted among the robots"; Δ-based detection in agent/coordination)
//   'h' / 'H': the 'u' / 'U' layout with a pass intent that is a handoff (TeamSay::handoff)
//   optionally one more character (10 at most, say_msg_size): the sender's intent, a key feature
//   of the paper's coordination (SayIntent): value 0..58 = handling the ball (go2ball or with the
//   ball) at that many predicted cycles (capped at 58), 59..69 = passing to teammate value - 58,
//   70 = not handling the ball. Messages without it decode with intent = nullopt.
// Frame: global (rcssserver's left-team frame), so both sides decode the same numbers.
// Measured and not kept (16 games, seeds 1-16, against exactly one on the ball 98.03%): a speaker
// off the ball also saying its body (one character, in place of the intent it does not need) fell
// to 97.92% (paired -0.10 +- 0.18; declined:j_view_other 228 -> 192 cycles, within the noise of
// 16 games); saying its body and velocity instead of the ball fell to 97.51% (-0.51 +- 0.25):
// the off-ball speakers' ball is needed (declined:ball_unseen 20 -> 35, j_view_none 70 -> 122).

#include <optional>
#include <string>
#include <string_view>

#include "unison/base/ids.hpp"
#include "unison/geom/vec2.hpp"

namespace unison {

/// What the sender is doing with the ball (agent/coordination: claims on the ball, the pass partner).
struct SayIntent {
  bool handling = false;  ///< executes a ball-handling task (go2ball, pass2player, dribble, ...)
  int cost = 0;           ///< [cycles, 0..58] its predicted cost c(r, a) for it (0 when holding the ball)
  std::optional<Unum> pass_to{};  ///< pass2player: the receiver it chose (implies handling, cost 0)
  friend bool operator==(const SayIntent&, const SayIntent&) = default;
};
inline constexpr int kSayIntentMaxCost = 58;

/// The key features a teammate broadcasts (the coordination issue reads them as evidence).
struct TeamSay {
  Vec2 sender_pos{};                  ///< [m, global]
  std::optional<Vec2> ball{};         ///< [m, global]
  std::optional<Vec2> ball_vel{};     ///< [m/cycle, global]; only together with ball
  bool stuck = false;                 ///< the sender believes itself stuck (header letter upper case)
  std::optional<SayIntent> intent{};  ///< the trailing intent character, when sent
  /// The intent's pass_to is a handoff: the ball the sender's kick (or tackle) sent is that
  /// teammate's wherever it heads (header 'h' / 'H' in place of 'u' / 'U'; only with ball).
  bool handoff = false;
  friend bool operator==(const TeamSay&, const TeamSay&) = default;
};

/// At most 9 characters, 10 with an intent. Out-of-range values are clamped to the grid (pitch + 5 m margin,
/// |v| <= 3).
std::string encode_say(const TeamSay& say);
/// nullopt for anything that is not one of our messages (other teams' say, garbage).
std::optional<TeamSay> decode_say(std::string_view text);

}  // namespace unison
