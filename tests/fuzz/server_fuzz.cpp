// libFuzzer target: the server's command handling must survive any datagram on any of its ports
// (init port, trainer, online coach, a connected player's, the trainer's, the coach's and a
// monitor's own port), interleaved with simulation steps: never crash, never hang.
//
// Input: chunks separated by 0xFF bytes. The first byte of a chunk picks the destination
// (low 3 bits) and whether a cycle (sensors + step) follows (bit 3); the rest is the datagram.
// Each input gets a fresh server (coach mode with referee, two players, a trainer, an online
// coach and a monitor connected), so a crash reproduces from its input alone.

#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "unison/base/clock.hpp"
#include "unison/net/memory_transport.hpp"
#include "unison/server/server.hpp"

using namespace unison;

namespace {

std::unique_ptr<net::MemoryTransport> open_at(net::MemoryNetwork& n, std::uint16_t port = 0) {
  auto t = n.open("127.0.0.1", port);
  if (!t) std::abort();
  return std::move(*t);
}

/// Sends `text` and returns the port the server answered from (0 if none).
std::uint16_t handshake(server::Server& s, net::MemoryTransport& c, std::uint16_t to,
                        const std::string& text) {
  (void)c.send(net::Endpoint{"127.0.0.1", to}, text + std::string(1, '\0'));
  s.poll();
  std::uint16_t from = 0;
  while (auto d = c.try_receive())
    if (d->from.port != to) from = d->from.port;
  return from;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  net::MemoryNetwork net;
  ManualClock clock;
  server::Options o;
  o.server.coach_w_referee = true;
  o.server.game_logging = false;
  o.server.text_logging = false;
  o.mini.seed = 7;
  server::Server s(
      o, open_at(net, 6000),
      [&net]() -> Expected<std::unique_ptr<net::Transport>> {
        return std::unique_ptr<net::Transport>(open_at(net));
      },
      clock);
  s.set_trainer_port(open_at(net, 6001));
  s.set_coach_port(open_at(net, 6002));
  auto player_l = open_at(net), player_r = open_at(net), trainer = open_at(net), coach = open_at(net),
       monitor = open_at(net), stranger = open_at(net);
  std::uint16_t ports[8] = {6000, 6001, 6002, 0, 0, 0, 0, 0};
  ports[3] = handshake(s, *player_l, 6000, "(init FuzzL (version 18) (goalie))");
  ports[4] = handshake(s, *player_r, 6000, "(init FuzzR (version 19))");
  ports[5] = handshake(s, *trainer, 6001, "(init (version 18))");
  ports[6] = handshake(s, *coach, 6002, "(init FuzzL (version 18))");
  (void)monitor->send(net::Endpoint{"127.0.0.1", 6000}, std::string("(dispinit version 5)") + '\0');
  s.poll();
  while (auto d = monitor->try_receive()) ports[7] = d->from.port;
  net::MemoryTransport* senders[8] = {stranger.get(), stranger.get(), stranger.get(), player_l.get(),
                                      player_r.get(), trainer.get(),  coach.get(),    monitor.get()};

  const std::string_view in(reinterpret_cast<const char*>(data), size);
  std::size_t pos = 0;
  int cycles = 0;
  while (pos < in.size()) {
    std::size_t end = in.find('\xff', pos);
    if (end == std::string_view::npos) end = in.size();
    const std::string_view chunk = in.substr(pos, end - pos);
    pos = end + 1;
    if (chunk.empty()) continue;
    const auto sel = static_cast<unsigned char>(chunk[0]);
    const int target = sel & 7;
    if (ports[target] != 0)
      (void)senders[target]->send(net::Endpoint{"127.0.0.1", ports[target]}, chunk.substr(1));
    s.poll();
    if ((sel & 8) != 0 && cycles < 200) {
      s.send_sensors(false);
      s.step();
      ++cycles;
    }
    // Keep the client queues short.
    for (auto* c :
         {player_l.get(), player_r.get(), trainer.get(), coach.get(), monitor.get(), stranger.get()})
      while (c->try_receive()) {
      }
  }
  return 0;
}
