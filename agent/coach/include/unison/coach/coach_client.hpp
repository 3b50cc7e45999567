#pragma once
// CoachClient: the online coach's connection to rcssserver / unison-server (port 6002) over a
// net::Transport, like helios-base's sample_coach:
//
//  * connect(): `(init TEAM (version V))`, retried; the answer `(init l ok)` comes from the
//    coach's own port, where everything after goes (SPEC §1.1). Then `(eye on)`, so the server
//    sends `(see_global ...)` every cycle and, in synch mode, `(think)`, answered by `(done)`.
//  * reads server_param, player_param and the player_type messages; knows the clock from
//    see_global, the play mode from the referee's hears, the teammates connected from
//    see_global, and their types from the server's `(change_player_type U T)` echoes.
//  * before the first kick-off (clock 0, not play_on) it assigns types to the roles
//    (assign_player_types) once every teammate is on the field or `wait_cycles` views at time 0
//    have passed (helios-base waits 10 stopped cycles), and again for late-comers; one
//    `(change_player_type UNUM TYPE)` per datagram, as rcssserver reads one coach command per
//    datagram. `(change_player_types ...)` is not used: rcssserver 19 does not dispatch it.
//  * exits cleanly when the server stays silent for `server_timeout_ms` (after one `(eye on)`
//    probe at half the time), and says `(bye)` when asked to stop. Any datagram that does not
//    parse is counted and dropped.

#include <array>
#include <atomic>
#include <chrono>
#include <optional>
#include <string>
#include <vector>

#include "unison/base/expected.hpp"
#include "unison/base/logger.hpp"
#include "unison/coach/type_assignment.hpp"
#include "unison/model/params.hpp"
#include "unison/model/play_mode.hpp"
#include "unison/net/transport.hpp"

namespace unison {

struct CoachOptions {
  std::string team = "Unison";
  int version = 18;              ///< protocol version of the init
  bool hetero = true;            ///< assign heterogeneous types (false: only watch and answer think)
  int wait_cycles = 10;          ///< views at time 0 before assigning without a full team
  int server_timeout_ms = 5000;  ///< [ms] exit when the server is silent this long
  int init_timeout_ms = 1000;    ///< [ms] wait per init attempt
  int init_retries = 5;
  std::string log_dir{};  ///< write <TEAM>-coach.json (types, roles, assignment) here
};

struct CoachSummary {
  std::string exit_reason{};
  int datagrams = 0;
  int garbage = 0;        ///< dropped: not parsable
  int server_errors = 0;  ///< (error ...)
  int warnings = 0;       ///< (warning ...), e.g. max_of_that_type_on_field
  int sent = 0;           ///< datagrams sent
  int thinks = 0;         ///< (think) answered with (done)
  int see_globals = 0;
  int changes_sent = 0;  ///< change_player_type commands
  int changes_ok = 0;    ///< (ok change_player_type U T) replies
  bool synch = false;
};

class CoachClient {
 public:
  CoachClient(net::Transport& transport, net::Endpoint server, CoachOptions options,
              std::array<RoleDemand, kMaxPlayers> roles, Logger& log);

  Expected<void> connect(const std::atomic<bool>* stop = nullptr);
  CoachSummary run(const std::atomic<bool>* stop = nullptr);
  /// One datagram from the server (public for tests). Returns false if dropped as garbage.
  bool handle_datagram(std::string_view data);

  [[nodiscard]] const CoachSummary& summary() const { return summary_; }
  [[nodiscard]] Side side() const { return side_; }
  [[nodiscard]] Cycle time() const { return time_; }
  [[nodiscard]] PlayMode play_mode() const { return mode_; }
  [[nodiscard]] const TeamTypes& team() const { return team_; }
  [[nodiscard]] const std::vector<PlayerType>& player_types() const { return types_; }
  [[nodiscard]] const PlayerParams& player_params() const { return pp_; }
  [[nodiscard]] const ServerParams& server_params() const { return sp_; }
  /// The last assignment sent (empty before).
  [[nodiscard]] const std::optional<TypeAssignment>& assignment() const { return assignment_; }
  [[nodiscard]] const std::array<RoleDemand, kMaxPlayers>& roles() const { return roles_; }

 private:
  void send(const std::string& text);
  [[nodiscard]] bool types_complete() const;
  void maybe_substitute();
  void write_log() const;

  net::Transport& transport_;
  net::Endpoint server_;
  CoachOptions options_;
  std::array<RoleDemand, kMaxPlayers> roles_;
  Logger& log_;
  CoachSummary summary_{};
  ServerParams sp_{};
  PlayerParams pp_{};
  bool have_pp_ = false;
  std::vector<PlayerType> types_{};
  std::vector<bool> type_seen_{};
  Side side_ = Side::Neutral;
  Cycle time_ = 0;
  PlayMode mode_ = PlayMode::BeforeKickOff;
  bool kicked_off_ = false;  ///< the clock passed 0 (substitutions count from then on)
  bool synch_ = false;
  TeamTypes team_{};
  std::array<bool, kMaxPlayers> requested_{};  ///< a change was sent for this unum
  int views_at_zero_ = 0;                      ///< see_globals (or thinks without see_global) at time 0
  int subs_done_ = 0;                          ///< confirmed substitutions after the first kick-off
  std::vector<int> used_count_{};              ///< per type: substitutions to it after the first kick-off
  std::optional<TypeAssignment> assignment_{};
  std::vector<std::string> warning_texts_{};
};

}  // namespace unison
