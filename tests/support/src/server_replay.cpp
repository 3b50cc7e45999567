#include "unison/test_support/server_replay.hpp"

#include <memory>
#include <optional>
#include <span>
#include <string_view>

#include "unison/net/memory_transport.hpp"
#include "unison/protocol/sexpr.hpp"
#include "unison/server/server.hpp"

namespace unison::test_support {
namespace {

/// The trace writes an embedded newline as the two characters "\n" (README.txt).
std::string unescape_nl(std::string s) {
  for (std::size_t p = s.find("\\n"); p != std::string::npos; p = s.find("\\n", p + 1)) s.replace(p, 2, "\n");
  return s;
}

}  // namespace

std::string trace_server_cmd(const std::vector<TraceLine>& trace) {
  std::string cmd;
  for (const TraceLine& l : trace)
    if (l.kind == TraceLine::Kind::Comment && l.text.starts_with("SERVER_CMD ")) cmd = l.text.substr(11);
  return cmd;
}

Expected<server::Options> golden_server_options(const std::string& cmd) {
  std::vector<std::string> words;
  std::string w;
  for (char c : cmd) {
    if (c == ' ') {
      if (!w.empty()) words.push_back(w);
      w.clear();
    } else if (c != '\'') {
      w += c;
    }
  }
  if (!w.empty()) words.push_back(w);
  std::vector<std::string_view> args;
  for (std::size_t i = 1; i < words.size(); ++i)
    if (words[i].find("log") == std::string::npos) args.push_back(words[i]);
  auto o = server::parse_command_line(std::span<const std::string_view>(args));
  if (!o) return unexpected(o.error());
  server::Options opt = *o;
  opt.server.game_logging = false;
  opt.server.text_logging = false;
  opt.mini.seed = 1;
  opt.mini.synch_timeout_ms = 20;  // only the connection preamble ever waits
  opt.mini.before_kick_off_step_ms = 0;
  return opt;
}

ServerReplay replay_on_server(const std::vector<TraceLine>& trace, const server::Options& options) {
  ServerReplay out;
  net::MemoryNetwork net;
  SteadyClock clock;
  // MemoryNetwork::open only fails on a port already taken; the ports here are distinct.
  auto bind = [&](std::uint16_t port) -> std::unique_ptr<net::MemoryTransport> {
    auto t = net.open("127.0.0.1", port);
    return t ? std::move(*t) : nullptr;
  };
  server::Server server(
      options, bind(6000),
      [&]() -> Expected<std::unique_ptr<net::Transport>> { return std::unique_ptr<net::Transport>(bind(0)); },
      clock);
  server.set_trainer_port(bind(6001));
  struct Peer {
    std::unique_ptr<net::MemoryTransport> socket;
    std::optional<net::Endpoint> server_port;  ///< its dedicated port once answered
  };
  std::map<std::string, Peer> peers;
  bool begin_seen = false;
  int groups_after_begin = 0;
  auto drain = [&] {
    for (auto& [who, p] : peers)
      while (auto d = p.socket->try_receive()) {
        if (!p.server_port && d->from.port != 6000 && d->from.port != 6001) p.server_port = d->from;
        out.received[who].push_back(
            ReplayedMessage{std::string(protocol::truncate_at_nul(d->data)), begin_seen, groups_after_begin});
      }
  };
  for (const TraceLine& l : trace) {
    if (l.kind == TraceLine::Kind::Comment && l.text.starts_with("BEGIN scenario")) begin_seen = true;
    if (l.kind != TraceLine::Kind::FromClient) continue;
    const std::string& who = l.client;
    const std::string datagram = unescape_nl(l.text);
    Peer& p = peers[who];
    if (!p.socket) p.socket = bind(0);
    drain();
    const bool init = datagram.starts_with("(init");
    const net::Endpoint first{"127.0.0.1", static_cast<std::uint16_t>(who == "t" ? 6001 : 6000)};
    const net::Endpoint to = init && !p.server_port ? first : p.server_port.value_or(first);
    (void)p.socket->send(to, datagram + std::string(1, '\0'));
    // Only an init is handled at once; the rest waits for the cycle, so that the sensors of the
    // cycle go out before its commands act.
    if (init) {
      server.poll();
      drain();
    }
    if (who == "t" && datagram.starts_with("(done)")) {
      // The trainer's (done) is the last datagram of a harness cycle: the server takes the
      // (done)s, steps and sends the next cycle's sensors at once (rcssserver's loop: step,
      // sensors, think, wait), so that a client that connected within the cycle gets its first
      // sensors after the step, as from rcssserver.
      if (begin_seen) ++groups_after_begin;
      drain();
      server.finish_synch_cycle();
      server.send_sensors(true);
      ++out.cycles;
      drain();
    }
  }
  return out;
}

}  // namespace unison::test_support
