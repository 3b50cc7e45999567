#pragma once
// TEST-ONLY: a real-server recording (golden/*/README.txt trace format) replayed against our
// Server in-process (core/net MemoryNetwork, synch mode) with the recorded client datagrams, the
// way the harness (tools/rcgold.py) drove rcssserver: every client datagram of the trace is sent
// in trace order; an (init ...) is handled at once (its reply names the client's dedicated port),
// the rest waits for the cycle; a trainer "(done)" closes a harness cycle: the server then takes
// the (done)s, runs the queued player commands after the trainer's placements, steps
// (Server::finish_synch_cycle) and sends the next cycle's sensors (send_sensors), in
// rcssserver's order. Everything every client received is returned, in order, tagged
// with where in the replay it arrived, so that each test picks what it compares.

#include <map>
#include <string>
#include <vector>

#include "unison/base/expected.hpp"
#include "unison/server/options.hpp"
#include "unison/test_support/fixture_trace.hpp"

namespace unison::test_support {

/// One datagram our server sent to a replayed client (trailing NULs stripped).
struct ReplayedMessage {
  std::string text{};
  bool after_begin = false;  ///< drained after the "# BEGIN scenario" line was reached
  /// harness cycles (trainer dones) after BEGIN when drained: the sensors sent after the step
  /// of the setup cycle (the first recorded after BEGIN) have 1
  int cycles_after_begin = 0;
};

struct ServerReplay {
  int cycles = 0;  ///< synch cycles run (one per trainer (done))
  std::map<std::string, std::vector<ReplayedMessage>> received{};  ///< per client ("t", "l1", ...)
};

/// The "# SERVER_CMD rcssserver a=b ..." header of a recording as our server's Options (the log
/// options dropped, logging off, seed 1, short synch timeout: only the preamble ever waits).
Expected<server::Options> golden_server_options(const std::string& server_cmd);

/// The SERVER_CMD header of a trace (without "SERVER_CMD "); empty when missing.
std::string trace_server_cmd(const std::vector<TraceLine>& trace);

/// Replays `trace` on a fresh Server built with `options`.
ServerReplay replay_on_server(const std::vector<TraceLine>& trace, const server::Options& options);

}  // namespace unison::test_support
