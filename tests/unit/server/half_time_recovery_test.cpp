// The kick-off that starts the second half recovers every player (rcssserver Stadium::kickOff ->
// recoveryPlayers -> Player::recoverAll: stamina_max, recovery 1, the type's effort_max and the full
// stamina_capacity), checked against the real server's full-match game log
// (fixtures/rcssserver-19/logs, HELIOS_A vs HELIOS_B, auto_mode, 2 halves of 3000 cycles):
// the players' (s stamina effort recovery capacity) at the last first-half show (2999) and at the
// first second-half show (3001, one step after the kick-off). Without it a team that spent its
// capacity in the first half plays the whole second half on no stamina recovery.
#include <gtest/gtest.h>

#include <cstdio>
#include <map>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "unison/server/match.hpp"
#include "unison/test_support/fixture_trace.hpp"

namespace unison::server {
namespace {

const std::string kLog =
    std::string(UNISON_FIXTURES_DIR) + "/rcssserver-19/logs/20261213053638-HELIOS_A_2-vs-HELIOS_B_2.rcg.gz";

struct Stam {
  int type = 0;
  double stamina = 0, effort = 0, recovery = 0, capacity = 0;
};
using Shows = std::map<PlayerId, Stam>;

/// The (s ...) of every player in the rcg show line of time `t` (the last one of that time).
Shows players_at(const std::vector<std::string>& lines, Cycle t) {
  Shows out;
  const std::string head = "(show " + std::to_string(t) + " ";
  for (const std::string& l : lines) {
    if (l.rfind(head, 0) != 0) continue;
    out.clear();
    // "((l 2) 3 0x1 x y vx vy body neck (v h 120) (fp 0 0) (s 8000 0.836462 1 26650.3) ..."
    for (std::size_t at = l.find("((", 0); at != std::string::npos; at = l.find("((", at + 2)) {
      char side = 0;
      int unum = 0, type = 0;
      if (std::sscanf(l.c_str() + at, "((%c %d) %d", &side, &unum, &type) != 3 ||
          (side != 'l' && side != 'r'))
        continue;
      const std::size_t s = l.find("(s ", at);
      if (s == std::string::npos) continue;
      Stam st;
      st.type = type;
      if (std::sscanf(l.c_str() + s, "(s %lf %lf %lf %lf)", &st.stamina, &st.effort, &st.recovery,
                      &st.capacity) != 4)
        continue;
      out[PlayerId{side == 'l' ? Side::Left : Side::Right, static_cast<Unum>(unum)}] = st;
    }
  }
  return out;
}

/// id -> (effort_max, stamina_inc_max) from the header's player_type lines.
std::map<int, std::pair<double, double>> type_table(const std::vector<std::string>& lines) {
  std::map<int, std::pair<double, double>> out;
  for (const std::string& l : lines) {
    if (l.rfind("(player_type ", 0) != 0) continue;
    int id = -1;
    double eff = 0, inc = 0;
    std::sscanf(l.c_str(), "(player_type (id %d)", &id);
    const auto e = l.find("(effort_max ");
    const auto i = l.find("(stamina_inc_max ");
    if (id < 0 || e == std::string::npos || i == std::string::npos) continue;
    std::sscanf(l.c_str() + e, "(effort_max %lf)", &eff);
    std::sscanf(l.c_str() + i, "(stamina_inc_max %lf)", &inc);
    out[id] = {eff, inc};
  }
  return out;
}

TEST(HalfTimeRecovery, SecondHalfKickOffRecoversPlayersLikeTheRealServer) {
  const auto lines = test_support::read_text_lines(kLog);
  ASSERT_FALSE(lines.empty()) << kLog;
  const ServerParams defaults;
  const Shows before = players_at(lines, 2999);
  const Shows after = players_at(lines, 3001);
  const auto types = type_table(lines);
  ASSERT_EQ(before.size(), 22u);
  ASSERT_EQ(after.size(), 22u);
  ASSERT_GE(types.size(), 18u);

  // 1. What the real server did: drained players come back with full capacity, recovery 1 and
  //    their type's effort_max (less at most one step of stamina increment on the capacity).
  int drained = 0;
  for (const auto& [id, st] : before) {
    if (st.capacity < 0.5 * defaults.stamina_capacity) ++drained;
    const Stam& a = after.at(id);
    EXPECT_GE(a.capacity, defaults.stamina_capacity - types.at(a.type).second - 1.0)
        << side_char(id.side) << id.unum;
    EXPECT_EQ(a.recovery, 1.0);
    EXPECT_NEAR(a.effort, types.at(a.type).first, 1e-6);
  }
  EXPECT_GE(drained, 5);  // the golden really exercises the recovery

  // 2. Ours: the same pre-half states on a Match in auto mode (half_time 5 s = 50 cycles), the
  //    referee's own second-half kick-off, then the first step of the half.
  ServerParams sp;
  sp.half_time = 5;
  sp.nr_extra_halfs = 0;
  sp.auto_mode = true;
  sp.kick_off_wait = 10;
  sp.ball_rand = sp.player_rand = sp.kick_rand = 0.0;
  SeededRng rng(1);
  Match m(sp, rng);
  m.add_default_rules();
  m.team(Side::Left).name = "HELIOS_A";
  m.team(Side::Right).name = "HELIOS_B";
  for (const auto& [id, st] : before) m.add_player(id, id.unum == 1);
  int steps = 0;
  while (m.mode() == PlayMode::BeforeKickOff && steps++ < 100) m.step();
  ASSERT_EQ(m.mode(), PlayMode::KickOffLeft);
  m.change_mode(PlayMode::PlayOn);
  while (m.time() < sp.half_time_cycles() - 1 && steps++ < 400) m.step();
  for (PlayerState& p : m.players()) {
    const Stam& st = before.at(p.id);
    p.stamina = st.stamina;
    p.effort = st.effort;
    p.recovery = st.recovery;
    p.capacity = st.capacity;
  }
  const int recoveries = m.recoveries();
  while (m.mode() != PlayMode::KickOffRight && steps++ < 400) m.step();
  ASSERT_EQ(m.mode(), PlayMode::KickOffRight);
  EXPECT_EQ(m.time(), sp.half_time_cycles());
  EXPECT_EQ(m.recoveries(), recoveries + 1);
  m.step();  // the first step of the second half (show 3001 in the golden)
  int checked = 0;
  const PlayerType& type0 = m.player_types().front();
  for (const PlayerState& p : m.players()) {
    const Stam& gold = after.at(p.id);
    // Nobody acts here, so our capacity is the full one; the golden's is at most one stamina
    // increment lower (its players dashed after the kick-off).
    EXPECT_EQ(p.capacity, sp.stamina_capacity) << side_char(p.id.side) << p.id.unum;
    EXPECT_NEAR(p.capacity, gold.capacity, types.at(gold.type).second + 1.0)
        << side_char(p.id.side) << p.id.unum;
    EXPECT_EQ(p.stamina, sp.stamina_max);
    EXPECT_EQ(p.recovery, gold.recovery);
    EXPECT_EQ(p.effort, type0.effort_max);  // our players are type 0; the golden's have their own
    ++checked;
  }
  EXPECT_EQ(checked, 22);
  std::printf("half-time recovery: %d golden players (%d drained before the half) checked, %d of ours\n",
              static_cast<int>(after.size()), drained, checked);
}

TEST(HalfTimeRecovery, GoalKickOffDoesNotRecover) {
  // A goal's kick-off is the referee's (GoalRule -> kick_off), not Stadium::kickOff.
  ServerParams sp;
  SeededRng rng(1);
  Match m(sp, rng);
  m.add_player({Side::Left, 2}, false);
  m.players().front().capacity = 100.0;
  m.players().front().stamina = 1000.0;
  const int recoveries = m.recoveries();
  m.kick_off(Side::Left);
  EXPECT_EQ(m.players().front().capacity, 100.0);
  EXPECT_EQ(m.players().front().stamina, 1000.0);
  EXPECT_EQ(m.recoveries(), recoveries);
  m.start_half_kick_off(Side::Left);  // time 0 < normal time: recovered
  EXPECT_EQ(m.players().front().capacity, sp.stamina_capacity);
  EXPECT_EQ(m.players().front().stamina, sp.stamina_max);
  EXPECT_EQ(m.recoveries(), recoveries + 1);
}

}  // namespace
}  // namespace unison::server
