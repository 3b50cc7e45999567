#pragma once
// The hand-built Match of the referee tests: the default referee rules, both goalies (unum 1) and
// a few field players, placed by hand; what the referees say is read back as messages or events.

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "unison/server/match.hpp"
#include "unison/server/referee.hpp"

namespace unison::server::testing {

struct MatchFixture {
  ServerParams sp;
  SeededRng rng;
  std::unique_ptr<Match> m;

  /// Left players 1..1+left_field (1 the goalie), right players 1 (goalie) and 2.
  MatchFixture(const ServerParams& p, std::uint64_t seed, const std::string& left, const std::string& right,
               int left_field = 1)
      : sp(p), rng(seed), m(std::make_unique<Match>(sp, rng)) {
    m->add_default_rules();
    m->team(Side::Left).name = left;
    m->team(Side::Right).name = right;
    m->add_player({Side::Left, 1}, true);
    for (int u = 2; u <= 1 + left_field; ++u) m->add_player({Side::Left, static_cast<Unum>(u)}, false);
    m->add_player({Side::Right, 1}, true);
    m->add_player({Side::Right, 2}, false);
  }
  /// `p` without the ball's, the players' and the kick's random noise: placements are exact.
  static ServerParams noiseless(ServerParams p) {
    p.ball_rand = p.player_rand = p.kick_rand = 0.0;
    return p;
  }

  PlayerState& p(Side s, Unum u) { return *m->player({s, u}); }
  void place(Side s, Unum u, Vec2 pos, double body = 0.0) {
    p(s, u).pos = pos;
    p(s, u).body = Angle::deg(body);
    p(s, u).vel = Vec2{};
  }
  std::vector<std::string> messages() {
    std::vector<std::string> out;
    for (auto& e : m->take_events())
      if (e.heard) out.push_back(e.message);
    return out;
  }
  std::vector<RefereeEvent> events() { return m->take_events(); }
};

}  // namespace unison::server::testing
