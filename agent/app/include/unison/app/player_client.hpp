#pragma once
// PlayerClient: one player's connection to rcssserver / unison-server over a net::Transport.
//
//  * connect(): `(init TEAM (version V)[ (goalie)])` (or `(reconnect TEAM UNUM)`) to the server's
//    well-known port, retried; the reply comes from the player's own port, where everything
//    after goes (SPEC §1.1). A `(error ...)` reply fails with the server's text.
//  * run(): feeds every datagram to the world model; garbage (unparsable, truncated) is counted,
//    logged and dropped. Synch mode (server_param synch_mode, or a `(think)` seen): one datagram
//    per cycle, the commands then `(done)`, sent on `(think)`. Real-time mode: decide when the
//    see of the current cycle arrives, or `realtime_wait_ms` after its sense_body.
//  * exits cleanly when the server stays silent for `server_timeout_ms` (it went away or was
//    restarted), or when asked to stop (then it says `(bye)`).

#include <atomic>
#include <chrono>
#include <fstream>
#include <memory>
#include <optional>
#include <string>

#include "unison/app/decision_log.hpp"
#include "unison/base/expected.hpp"
#include "unison/base/logger.hpp"
#include "unison/decision/brain.hpp"
#include "unison/net/transport.hpp"
#include "unison/protocol/client_messages.hpp"
#include "unison/worldmodel/world_model.hpp"

namespace unison {

struct PlayerOptions {
  std::string host = "127.0.0.1";
  std::uint16_t port = 6000;
  std::string team = "Unison";
  bool goalie = false;
  std::optional<Unum> unum{};             ///< set: reconnect as this player instead of init
  int version = 18;                       ///< protocol 18 or 19
  bool gaussian_see = false;              ///< send (gaussian_see) after init (rcssserver 19 noise model)
  Strategy strategy = Strategy::Default;  ///< unison-player's default is Paper (main.cpp)
  bool comm = true;                       ///< false: no say, heard teammate messages dropped (--comm=off)
  std::string models_dir{};               ///< Paper: folder of projector.nn / dynamics.nn
  std::string log_dir{};                  ///< decision log folder; empty = no decision log
  /// With log_dir: also write <log_dir>/<team>-<unum>.msgs, every datagram received ("< " line)
  /// and sent ("> " line) after a "# version V gaussian G comm C goalie K" header, so that the world
  /// model can be replayed offline on exactly this input (unison-wmreplay).
  bool transcript = false;
  std::string ready_file{};      ///< created once the server accepted the init (start scripts wait for it)
  int server_timeout_ms = 5000;  ///< [ms] exit when the server is silent this long
  int init_timeout_ms = 1000;    ///< [ms] wait per init attempt
  int init_retries = 5;
  int realtime_wait_ms = 30;  ///< [ms] real-time mode: wait this long for the see after a sense_body
};

struct RunSummary {
  std::string exit_reason;
  int decisions = 0;      ///< cycles decided
  int datagrams = 0;      ///< datagrams received
  int garbage = 0;        ///< dropped: not parsable
  int muted_hears = 0;    ///< --comm=off: teammate messages ignored
  int server_errors = 0;  ///< (error ...) replies
  int sent = 0;           ///< datagrams sent
  bool synch = false;
};

class PlayerClient {
 public:
  /// Paper strategy: `coordinator` (make_coordinator), else one made from options.models_dir;
  /// without either the player plays Default (with a warning).
  PlayerClient(net::Transport& transport, net::Endpoint server, PlayerOptions options,
               const FormationSet& formations, Logger& log,
               std::unique_ptr<coordination::Coordinator> coordinator = nullptr);

  /// The init/reconnect handshake. Errors: no reply after the retries, or the server's (error ...).
  Expected<void> connect(const std::atomic<bool>* stop = nullptr);
  /// The main loop until the server goes away or `stop` becomes true.
  RunSummary run(const std::atomic<bool>* stop = nullptr);

  /// One datagram from the server (the loop's body; public for tests). Returns false if dropped.
  bool handle_datagram(std::string_view data);
  /// Decides and sends this cycle's commands now (the loop calls it at the right moment).
  void act();

  [[nodiscard]] const WorldModel& world() const { return wm_; }
  [[nodiscard]] const RunSummary& summary() const { return summary_; }
  [[nodiscard]] const net::Endpoint& server() const { return server_; }
  /// The commands of a decision as one datagram (with `(done)` in synch mode).
  static std::vector<protocol::PlayerCommand> commands_of(const Decision& d, bool synch);

 private:
  void send(const std::string& text);
  void write_transcript(char direction, std::string_view text);  ///< '<' received, '>' sent

  net::Transport& transport_;
  net::Endpoint server_;
  std::string datagram_;  ///< send(): the outgoing text with its NUL, reused from cycle to cycle
  PlayerOptions options_;
  Logger& log_;
  WorldModel wm_;
  Brain brain_;
  std::optional<DecisionLog> dlog_;
  std::ofstream transcript_;  ///< PlayerOptions::transcript (closed when off)
  RunSummary summary_{};
  bool synch_ = false;
  bool connected_ = false;
  int sense_count_ = 0;     ///< sense_bodies received
  int decided_sense_ = -1;  ///< sense_count_ when we last acted
  std::optional<std::chrono::steady_clock::time_point> decide_by_{};
};

}  // namespace unison
