// server-mini benchmark: one whole server cycle with 22 connected players over core/net's
// in-memory transport: receive and execute their commands, step the match (physics + referee),
// and send every sensor message (sense_body, see every 2 steps in normal view, hear of says,
// think). Goal (issue 3): <= 0.2 ms per cycle. Also the see message alone.

#include <benchmark/benchmark.h>

#include <memory>
#include <string>
#include <vector>

#include "unison/net/memory_transport.hpp"
#include "unison/server/sensors.hpp"
#include "unison/server/server.hpp"

namespace {

using namespace unison;

struct Bench {
  net::MemoryNetwork net;
  ManualClock clock;
  std::unique_ptr<server::Server> srv;
  std::vector<std::unique_ptr<net::MemoryTransport>> clients;
  std::vector<net::Endpoint> own;

  Bench() {
    server::Options o;
    o.server.game_logging = false;
    o.server.text_logging = false;
    o.mini.seed = 1;
    auto port = net.open("127.0.0.1", 6000);
    srv = std::make_unique<server::Server>(
        o, std::unique_ptr<net::Transport>(std::move(*port)),
        [this]() -> Expected<std::unique_ptr<net::Transport>> {
          auto t = net.open();
          if (!t) return unexpected(t.error());
          return std::unique_ptr<net::Transport>(std::move(*t));
        },
        clock);
    for (int i = 0; i < 22; ++i) {
      auto t = net.open();
      clients.push_back(std::move(*t));
      const std::string init = std::string(i < 11 ? "(init TeamA (version 18)" : "(init TeamB (version 18)") +
                               (i % 11 == 0 ? " (goalie))" : ")") + std::string(1, '\0');
      (void)clients.back()->send(net::Endpoint{"127.0.0.1", 6000}, init);
      srv->poll();
      own.push_back(clients.back()->try_receive()->from);
      while (clients.back()->try_receive()) {
      }
    }
    // Players spread over the pitch, ball in play.
    int k = 0;
    for (auto& p : srv->match().players()) {
      p.pos =
          Vec2{-45.0 + 4.0 * (k % 11) + (p.id.side == Side::Right ? 2.0 : 0.0), -25.0 + 5.0 * (k / 2 % 11)};
      ++k;
    }
    srv->match().change_mode(PlayMode::PlayOn);
  }

  void cycle(int t) {
    for (std::size_t i = 0; i < clients.size(); ++i) {
      std::string cmd =
          (t + static_cast<int>(i)) % 3 == 0 ? "(turn 20)(turn_neck 5)" : "(dash 60)(turn_neck -5)";
      if (i % 11 == 3 && t % 2 == 0) cmd += "(say \"abc\")";
      cmd.push_back('\0');
      (void)clients[i]->send(own[i], cmd);
    }
    srv->poll();
    srv->step();
    srv->send_sensors(true);
    for (auto& c : clients)
      while (c->try_receive()) {
      }
  }
};

void BM_ServerCycle22Players(benchmark::State& state) {
  Bench b;
  int t = 0;
  for (auto _ : state) b.cycle(t++);
  state.counters["steps"] = static_cast<double>(b.srv->stats().steps);
}
BENCHMARK(BM_ServerCycle22Players)->Unit(benchmark::kMicrosecond);

void BM_SeeMessage(benchmark::State& state) {
  Bench b;
  const auto& m = b.srv->match();
  const PlayerState& p = m.players()[5];
  server::SensorState s;
  s.synch_see = true;
  SeededRng rng(2);
  std::string out;
  for (auto _ : state) {
    const auto see = server::make_see(m, p, s, rng);
    out = protocol::to_string(protocol::ServerMessage{see});
    benchmark::DoNotOptimize(out);
  }
}
BENCHMARK(BM_SeeMessage)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
