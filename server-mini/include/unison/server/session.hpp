#pragma once
// Player connection handling on the init port (rcssserver Stadium::parsePlayerInit and
// initPlayer/reconnectPlayer): reading (init ...) / (reconnect ...), team registration (first
// team name = left side), uniform numbers, the goalie, and rcssserver 19's exact error replies
// (golden/errors/errors.txt). The replies are the bare tokens; the caller wraps them as
// "(error TOKEN)" through core/protocol's serializer.

#include <optional>
#include <string>
#include <string_view>

#include "unison/base/expected.hpp"
#include "unison/base/ids.hpp"
#include "unison/model/play_mode.hpp"

namespace unison::server {

/// A successfully read (init TEAM [(version V)] [(goalie)]).
struct InitRequest {
  std::string team;
  double version = 3.0;  ///< rcssserver's default when (version) is absent
  bool goalie = false;
};

/// Reads an init datagram (NUL-truncated; a trailing newline is whitespace). The error message is
/// rcssserver's reply token: "unknown_command" (not an init), "illegal_teamname" (no name),
/// "illegal_teamname_or_too_long_teamname" (16+ characters or one outside rcssserver's scanset
/// [+-_a-zA-Z0-9], which is a RANGE 0x2B..0x5F plus letters and digits), "illegal_command_form"
/// (bad version, unknown option, junk).
Expected<InitRequest> parse_player_init(std::string_view datagram);

/// A read (reconnect TEAM UNUM). `unum` is empty when it was missing (rcssserver then replies
/// illegal_command_form AND no_such_team_or_player).
struct ReconnectRequest {
  std::string team;
  std::optional<Unum> unum{};
};
/// nullopt when the datagram is not a reconnect at all.
std::optional<ReconnectRequest> parse_reconnect(std::string_view datagram);

/// True when the team name passes rcssserver's scanset (letters, digits, 0x2B..0x5F), 1..15 chars.
bool valid_team_name(std::string_view name);

inline constexpr double kMaxProtocolVersion = 19.0;

/// The two teams and which uniform numbers are taken.
class TeamRegistry {
 public:
  struct Joined {
    PlayerId id;
    bool goalie = false;
  };
  /// Registers a player. Errors (reply tokens): "no_more_team" (a third team name),
  /// "no_more_player_or_goalie_or_illegal_client_version" (12th player, second goalie, version
  /// outside [1, 19]). As rcssserver, the team name is registered even when the version is bad.
  Expected<Joined> join(const InitRequest& req);
  /// Reconnect to an existing player slot: errors "cannot_reconnect_while_playon" (in play_on,
  /// checked first), "no_such_team_or_player".
  Expected<PlayerId> reconnect(const ReconnectRequest& req, PlayMode mode) const;
  /// A player said (bye): its slot becomes free for a reconnect, not for a new init.
  void leave(PlayerId id);

  [[nodiscard]] std::optional<Side> side_of(std::string_view team) const;
  [[nodiscard]] const std::string& name(Side s) const { return names_[s == Side::Left ? 0 : 1]; }
  [[nodiscard]] bool used(PlayerId id) const;
  [[nodiscard]] int size(Side s) const;

 private:
  struct Slot {
    bool used = false;
    bool connected = false;
    bool goalie = false;
  };
  std::string names_[2];
  Slot slots_[2][kMaxPlayers]{};
};

}  // namespace unison::server
