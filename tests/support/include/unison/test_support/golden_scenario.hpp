#pragma once
// TEST-ONLY: one scenario of the rcssserver-19 golden physics/referee recordings
// (tests/fixtures/rcssserver-19/golden/{physics,referee}/*.txt[.gz]), typed by core/protocol,
// in the order the harness produced it: the trainer's commands, the players' datagrams and the
// (fullstate ...) every player received. A replay (core/sim or our server) applies the events
// in order, steps at the trainer's (done) and compares with the following fullstates.

#include <string>
#include <vector>

#include "unison/base/expected.hpp"
#include "unison/model/params.hpp"
#include "unison/protocol/client_messages.hpp"
#include "unison/protocol/server_messages.hpp"

namespace unison::test_support {

struct ScenarioEvent {
  enum class Kind { Trainer, PlayerDatagram, Fullstate };
  Kind kind = Kind::Trainer;
  int line = 0;                      ///< line in the recording
  std::string client{};              ///< "t", "l1", ...
  protocol::CoachCommand trainer{};  ///< Trainer: one command (a datagram gives one event each)
  std::vector<protocol::PlayerCommand> commands{};  ///< PlayerDatagram: in datagram order
  std::string datagram{};                           ///< PlayerDatagram: as sent
  protocol::Fullstate fullstate{};                  ///< Fullstate: as `client` received it
};

struct GoldenScenario {
  std::string name{};                          ///< file name without extension
  std::string server_cmd{};                    ///< the "# SERVER_CMD ..." header line
  bool referee = false;                        ///< server::coach_w_referee=true (referee active)
  ServerParams sp{};                           ///< the first (server_param ...) a client received
  PlayerType type0{};                          ///< (player_type (id 0) ...)
  std::vector<protocol::Fullstate> initial{};  ///< the fullstates of the last cycle before "# BEGIN scenario"
  std::vector<ScenarioEvent> events{};         ///< from "# BEGIN scenario" to "# END"
};

/// Reads a scenario (.txt or .txt.gz). Every datagram must parse; errors name "file:line".
Expected<GoldenScenario> read_golden_scenario(const std::string& path);

}  // namespace unison::test_support
