// The foul referee (rcssserver FoulRef / Referee::checkFoul, Stadium::yellowCard/redCard,
// Player::discard) on hand-built Match situations, the v14 sense_body / fullstate / see_global
// markers, and the real server's full-match logs (fixtures/rcssserver-19/logs, HELIOS_A vs
// HELIOS_B): at every foul_charge in the rcl, a tackle of the fouling side in the rcl and the
// rcg, the ball placed at the tackler, the free kick 31 stoppage cycles later, and the cards.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <map>
#include <memory>
#include <regex>
#include <string>
#include <vector>

#include "match_fixture.hpp"
#include "unison/model/pitch.hpp"
#include "unison/server/coach_view.hpp"
#include "unison/server/match.hpp"
#include "unison/server/referee.hpp"
#include "unison/server/sensors.hpp"
#include "unison/test_support/fixture_trace.hpp"

namespace unison::server {
namespace {

using Msgs = std::vector<std::string>;

// A dribbler r2 at (0.65, 0) with the ball at (1.25, 0) in its kickable area, facing +x (away
// from the tackler); the tackler l2 at (0, 0) facing the ball: tackled from behind. The ball is
// 1.25 m ahead, so even the foul exponent's failure probability is (1.25/2)^10 < 1 %.
struct Fixture : testing::MatchFixture {
  explicit Fixture(double detect = 1.0, Vec2 at = {0.0, 0.0})
      : MatchFixture(foul_params(detect), 7, "FoulL", "FoulR") {
    place(Side::Left, 1, {-50, 0});
    place(Side::Right, 1, {50, 0}, 180);
    set_up(at);
  }
  static ServerParams foul_params(double detect) {
    ServerParams p = noiseless({});
    p.foul_detect_probability = detect;  // the default type's foul_detect_probability
    return p;
  }
  void set_up(Vec2 at, double victim_body = 0.0) {
    place(Side::Left, 2, at);
    place(Side::Right, 2, at + Vec2{0.65, 0.0}, victim_body);
    m->place_ball(at + Vec2{1.25, 0.0});
    m->change_mode(PlayMode::PlayOn);
    m->take_events();
  }
  /// The dribbler dashes, then l2 tackles towards +x (with or without the foul flag).
  sim::CommandOutcome dribble_and_tackle(bool foul, bool dash = true) {
    if (dash) m->apply_command({Side::Right, 2}, Dash{10.0, 0.0});
    Tackle t;
    t.power_or_angle = 0.0;
    if (foul) t.foul = true;
    return m->apply_command({Side::Left, 2}, t);
  }
};

TEST(FoulRule, IntentionalFoulFromBehindIsAYellowCardThenFreeKick) {
  Fixture f;
  const auto out = f.dribble_and_tackle(true);
  ASSERT_TRUE(out.tackle && out.tackle->ball_pushed && out.tackle->foul);
  EXPECT_EQ(f.m->mode(), PlayMode::FoulChargeLeft);
  EXPECT_EQ(f.messages(), (Msgs{"foul_charge_l", "yellow_card_l_2"}));
  // The ball at the tackler, at rest (the tackle's push is dropped).
  EXPECT_NEAR(f.m->ball().pos.x, 0.0, 1e-9);
  EXPECT_NEAR(f.m->ball().pos.y, 0.0, 1e-9);
  EXPECT_EQ(f.m->ball().accel, Vec2{});
  // The dribbler is charged and frozen; the foul tackler is not (tackle_cycles 0).
  EXPECT_EQ(f.p(Side::Right, 2).foul_cycles, f.sp.foul_cycles);
  EXPECT_TRUE(f.p(Side::Right, 2).command_done);
  EXPECT_EQ(f.p(Side::Left, 2).tackle_cycles, 0);
  EXPECT_EQ(f.m->discipline({Side::Left, 2}), (Discipline{1, 1, false}));
  EXPECT_TRUE(f.m->has_yellow_card({Side::Left, 2}));
  // The charged player cannot act until foul_cycles steps have counted down.
  EXPECT_FALSE(f.m->apply_command({Side::Right, 2}, Dash{100.0, 0.0}).taken);
  int steps = 0, shown = 0;
  while (f.p(Side::Right, 2).foul_cycles > 0) {
    f.m->step();
    ++steps;
    if (f.m->foul_charged_shown({Side::Right, 2})) ++shown;
  }
  EXPECT_EQ(steps, f.sp.foul_cycles);
  EXPECT_FALSE(f.p(Side::Right, 2).command_done);
  // The rcg's FOUL_CHARGED bit: in foul_cycles shows (the real log: 5 shows after the call).
  f.m->step();
  ++steps;
  if (f.m->foul_charged_shown({Side::Right, 2})) ++shown;
  EXPECT_EQ(shown, f.sp.foul_cycles);
  EXPECT_FALSE(f.m->foul_charged_shown({Side::Left, 2}));
  // 31 stoppage cycles in all (FoulRef's ++count > AFTER_FOUL_WAIT), then free_kick_r; the left
  // side has been cleared 9.15 m from the ball.
  while (f.m->mode() == PlayMode::FoulChargeLeft && steps < 100) {
    f.m->step();
    ++steps;
  }
  EXPECT_EQ(steps, FoulRule::kAfterFoulWait + 1);
  EXPECT_EQ(f.m->mode(), PlayMode::FreeKickRight);
  EXPECT_EQ(f.messages(), (Msgs{"free_kick_r"}));
  EXPECT_GE(f.p(Side::Left, 2).pos.dist(f.m->ball().pos), ServerParams::kKickOffClearDistance);
  std::printf("intentional foul: %d stoppage cycles, l2 cleared to %.3f m\n", steps,
              f.p(Side::Left, 2).pos.dist(f.m->ball().pos));
}

TEST(FoulRule, SecondYellowIsRedAndThePlayerLeaves) {
  Fixture f;
  f.dribble_and_tackle(true);
  ASSERT_EQ(f.messages(), (Msgs{"foul_charge_l", "yellow_card_l_2"}));
  // Play resumes; the same dribble and foul again (the dribbler's freeze is over).
  f.p(Side::Right, 2).foul_cycles = 0;
  f.p(Side::Right, 2).command_done = false;
  f.m->step();
  f.set_up({10.0, 5.0});
  f.dribble_and_tackle(true);
  EXPECT_EQ(f.messages(), (Msgs{"foul_charge_l", "yellow_card_l_2", "red_card_l_2"}));
  const PlayerState& l2 = f.p(Side::Left, 2);
  EXPECT_FALSE(l2.enabled);
  EXPECT_EQ(l2.pos, (Vec2{-6.0, -37.0}));  // Player::disable: (-3 unum side, -37)
  EXPECT_EQ(l2.vel, Vec2{});
  EXPECT_EQ(f.m->discipline({Side::Left, 2}), (Discipline{2, 2, true}));
  EXPECT_TRUE(f.m->has_red_card({Side::Left, 2}));
  EXPECT_EQ(f.m->player_count(Side::Left), 1);
  // The free kick spot is where the tackler stood, not where it was sent.
  EXPECT_NEAR(f.m->ball().pos.x, 10.0, 1e-9);
  EXPECT_NEAR(f.m->ball().pos.y, 5.0, 1e-9);
  // A direct red card (the monitor's (dispcard 2 2 red)).
  Fixture r;
  r.m->red_card({Side::Right, 2});
  EXPECT_EQ(r.messages(), (Msgs{"red_card_r_2"}));
  EXPECT_EQ(r.p(Side::Right, 2).pos, (Vec2{6.0, -37.0}));
  r.m->red_card({Side::Right, 2});  // a disabled player gets no further card
  EXPECT_TRUE(r.messages().empty());
}

TEST(FoulRule, RedCardProbabilityTurnsTheYellowRed) {
  ServerParams sp;
  sp.ball_rand = sp.player_rand = sp.kick_rand = 0.0;
  sp.foul_detect_probability = 1.0;
  sp.red_card_probability = 1.0;
  SeededRng rng{3};
  Match m(sp, rng);
  m.add_default_rules();
  m.team(Side::Left).name = "FoulL";
  m.team(Side::Right).name = "FoulR";
  m.add_player({Side::Left, 4}, false).pos = Vec2{0.0, 0.0};
  m.add_player({Side::Right, 7}, false).pos = Vec2{0.65, 0.0};
  m.player({Side::Left, 4})->body = Angle{};
  m.player({Side::Right, 7})->body = Angle{};
  m.place_ball({1.25, 0.0});
  m.change_mode(PlayMode::PlayOn);
  m.take_events();
  m.apply_command({Side::Right, 7}, Dash{10.0, 0.0});
  Tackle t;
  t.foul = true;
  m.apply_command({Side::Left, 4}, t);
  Msgs got;
  for (auto& e : m.take_events()) got.push_back(e.message);
  EXPECT_EQ(got, (Msgs{"foul_charge_l", "red_card_l_4"}));
  EXPECT_FALSE(m.player({Side::Left, 4})->enabled);
}

TEST(FoulRule, UnintentionalFoulNeedsADashingDribblerChargedFromBehind) {
  {
    Fixture f;  // plain tackle from behind on a dashing dribbler: a foul, no card, no freeze
    const auto out = f.dribble_and_tackle(false);
    ASSERT_TRUE(out.tackle && out.tackle->ball_pushed);
    EXPECT_EQ(f.messages(), (Msgs{"foul_charge_l"}));
    EXPECT_EQ(f.p(Side::Right, 2).foul_cycles, 0);
    EXPECT_EQ(f.m->discipline({Side::Left, 2}), (Discipline{0, 1, false}));
    EXPECT_EQ(f.p(Side::Left, 2).tackle_cycles, f.sp.tackle_cycles);  // a normal tackle's freeze
  }
  {
    Fixture f;  // the dribbler did not dash: no foul
    f.dribble_and_tackle(false, false);
    EXPECT_TRUE(f.messages().empty());
    EXPECT_EQ(f.m->mode(), PlayMode::PlayOn);
  }
  {
    Fixture f;  // the dribbler dashed in the previous cycle: still "dashed"
    f.m->apply_command({Side::Right, 2}, Dash{10.0, 0.0});
    f.m->step();
    f.set_up({0.0, 0.0});
    f.dribble_and_tackle(false, false);
    EXPECT_EQ(f.messages(), (Msgs{"foul_charge_l"}));
  }
  {
    Fixture f;  // two cycles ago: no longer
    f.m->apply_command({Side::Right, 2}, Dash{10.0, 0.0});
    f.m->step();
    f.m->step();
    f.set_up({0.0, 0.0});
    f.dribble_and_tackle(false, false);
    EXPECT_TRUE(f.messages().empty());
  }
  {
    Fixture f;  // facing the tackler: a fair tackle
    f.set_up({0.0, 0.0}, 180.0);
    f.dribble_and_tackle(false);
    EXPECT_TRUE(f.messages().empty());
  }
  {
    Fixture f;  // an intentional foul seen but not from behind: foul, no card, still charged
    f.set_up({0.0, 0.0}, 180.0);
    f.dribble_and_tackle(true);
    EXPECT_EQ(f.messages(), (Msgs{"foul_charge_l"}));
    EXPECT_EQ(f.p(Side::Right, 2).foul_cycles, f.sp.foul_cycles);
  }
  {
    Fixture f(0.0);  // foul_detect_probability 0: the intentional foul goes unseen, still frozen
    f.dribble_and_tackle(true);
    EXPECT_TRUE(f.messages().empty());
    EXPECT_EQ(f.m->mode(), PlayMode::PlayOn);
    EXPECT_EQ(f.p(Side::Right, 2).foul_cycles, f.sp.foul_cycles);
  }
  {
    // With the default 0.5, over many independent tackles about half the plain ones are called.
    int called = 0;
    constexpr int kTrials = 400;
    for (int i = 0; i < kTrials; ++i) {
      Fixture f(0.5);
      f.rng = SeededRng{static_cast<std::uint64_t>(100 + i)};
      f.dribble_and_tackle(false);
      if (f.m->mode() == PlayMode::FoulChargeLeft) ++called;
    }
    EXPECT_GT(called, kTrials * 4 / 10);
    EXPECT_LT(called, kTrials * 6 / 10);
    std::printf("unintentional fouls called: %d of %d (foul_detect_probability 0.5)\n", called, kTrials);
  }
}

TEST(FoulRule, FreeKickSpotAndIndirectFreeKickInTheFoulersArea) {
  {
    // Left tackles in the right side's penalty area: the ball moves out of it (the fouled side's
    // free kick is never inside its own area), free_kick_r.
    Fixture f(1.0, {45.0, 5.0});
    f.dribble_and_tackle(false);
    ASSERT_EQ(f.m->mode(), PlayMode::FoulChargeLeft);
    EXPECT_LT(f.m->ball().pos.x, 36.0);
    EXPECT_NEAR(f.m->ball().pos.x, 36.0, 1e-6);
    EXPECT_NEAR(f.m->ball().pos.y, Pitch::kPenaltyAreaHalfWidth, 1e-6);
    for (int i = 0; i <= FoulRule::kAfterFoulWait; ++i) f.m->step();
    EXPECT_EQ(f.m->mode(), PlayMode::FreeKickRight);
  }
  {
    // Left tackles in its own penalty area (a defender's foul): indirect_free_kick_r there, the
    // left side cleared 5.5 m (the goal-area distance).
    Fixture f(1.0, {-44.0, 3.0});
    f.dribble_and_tackle(false);
    ASSERT_EQ(f.m->mode(), PlayMode::FoulChargeLeft);
    EXPECT_NEAR(f.m->ball().pos.x, -44.0, 1e-9);
    for (int i = 0; i < FoulRule::kAfterFoulWait; ++i) f.m->step();
    EXPECT_EQ(f.m->mode(), PlayMode::FoulChargeLeft);
    const double d = f.p(Side::Left, 2).pos.dist(f.m->ball().pos);
    EXPECT_GE(d, Pitch::kGoalAreaLength);
    EXPECT_LT(d, ServerParams::kKickOffClearDistance);
    f.m->step();
    EXPECT_EQ(f.m->mode(), PlayMode::IndFreeKickRight);
  }
  {
    // A tackle inside the goal area: the ball on the goal area's front line.
    Fixture f(1.0, {49.0, 0.0});
    f.dribble_and_tackle(false);
    ASSERT_EQ(f.m->mode(), PlayMode::FoulChargeLeft);
    EXPECT_LT(f.m->ball().pos.x, Pitch::kHalfLength - Pitch::kPenaltyAreaLength);
  }
  {
    // No foul call in a penalty shoot-out.
    Fixture f;
    f.m->change_mode(PlayMode::PenaltyTakenLeft);
    f.m->take_events();
    Tackle t;
    t.foul = true;
    f.m->apply_command({Side::Right, 2}, Dash{10.0, 0.0});
    f.m->apply_command({Side::Left, 2}, t);
    for (const auto& e : f.m->take_events()) EXPECT_EQ(e.message.find("foul_charge"), std::string::npos);
  }
}

TEST(FoulRule, SenseBodyFullstateAndSeeGlobalMarkers) {
  Fixture f;
  f.dribble_and_tackle(true);
  SensorState s14;
  s14.version = 14;
  const std::string victim =
      protocol::to_string(protocol::ServerMessage{make_sense_body(*f.m, f.p(Side::Right, 2), s14)});
  EXPECT_NE(victim.find("(foul (charged 5) (card none))"), std::string::npos) << victim;
  const std::string fouler =
      protocol::to_string(protocol::ServerMessage{make_sense_body(*f.m, f.p(Side::Left, 2), s14)});
  EXPECT_NE(fouler.find("(foul (charged 0) (card yellow))"), std::string::npos) << fouler;
  // fullstate v14+: "f" for the charged player, "y" for the carded one; v13 has neither.
  const std::string fs =
      protocol::to_string(protocol::ServerMessage{make_fullstate(*f.m, f.p(Side::Left, 2), s14)});
  EXPECT_TRUE(std::regex_search(fs, std::regex(R"(\(\(p r 2 0\)[^(]*(\([^)]*\) ?)*\(stamina [^)]*\) f\))")))
      << fs;
  EXPECT_TRUE(std::regex_search(fs, std::regex(R"(\(\(p l 2 0\)[^(]*(\([^)]*\) ?)*\(stamina [^)]*\) y\))")))
      << fs;
  SensorState s13;
  s13.version = 13;
  const std::string fs13 =
      protocol::to_string(protocol::ServerMessage{make_fullstate(*f.m, f.p(Side::Left, 2), s13)});
  EXPECT_EQ(fs13.find(") f)"), std::string::npos) << fs13;
  EXPECT_EQ(fs13.find(") y)"), std::string::npos) << fs13;
  // The coach's see_global (v14) marks them too; (look) does not.
  const std::string sg = serialize_global_view(*f.m, false, 14, {});
  EXPECT_NE(sg.find("((p \"FoulR\" 2) 0.65 0 0 0 0 0 f)"), std::string::npos) << sg;
  EXPECT_NE(sg.find("((p \"FoulL\" 2) 0 0 0 0 0 0 y)"), std::string::npos) << sg;
  const std::string look = serialize_global_view(*f.m, true, 14, {});
  EXPECT_EQ(look.find(" f)"), std::string::npos) << look;
  std::printf("v14 sense_body: %s\n", victim.substr(victim.find("(foul")).c_str());
}

// ---------------------------------------------------------------- the real server's log

const std::string kLogStem =
    std::string(UNISON_FIXTURES_DIR) + "/rcssserver-19/logs/20261213053638-HELIOS_A_2-vs-HELIOS_B_2";

struct ShowPlayer {
  unsigned state = 0;
  double x = 0, y = 0;
};
struct Show {
  double bx = 0, by = 0, bvx = 0, bvy = 0;
  std::map<std::pair<char, int>, ShowPlayer> players;
};

Show parse_show(const std::string& l) {
  Show s;
  std::sscanf(l.c_str(), "(show %*d ((b) %lf %lf %lf %lf)", &s.bx, &s.by, &s.bvx, &s.bvy);
  for (std::size_t at = l.find("((", 1); at != std::string::npos; at = l.find("((", at + 2)) {
    char side = 0;
    int unum = 0;
    ShowPlayer p;
    if (std::sscanf(l.c_str() + at, "((%c %d) %*d %x %lf %lf", &side, &unum, &p.state, &p.x, &p.y) == 5 &&
        (side == 'l' || side == 'r'))
      s.players[{side, unum}] = p;
  }
  return s;
}

TEST(FoulRule, RealServerLogFoulsTacklesAndCards) {
  const auto rcl = test_support::read_text_lines(kLogStem + ".rcl.gz");
  const auto rcg = test_support::read_text_lines(kLogStem + ".rcg.gz");
  ASSERT_FALSE(rcl.empty());
  ASSERT_FALSE(rcg.empty());
  constexpr unsigned kTackle = 0x1000, kFoulCharged = 0x20000, kYellow = 0x40000;
  const std::regex foul_re(R"(^(\d+),(\d+)\t\(referee foul_charge_([lr])\))");
  const std::regex card_re(R"(^(\d+),\d+\t\(referee yellow_card_([lr])_(\d+)\))");
  int fouls = 0, with_tackle_cmd = 0, intentional = 0, charged_seen = 0, tackler_near = 0, free_kicks = 0;
  int yellows = 0, yellow_flags = 0;
  std::map<int, int> charged_shows;  // shows with FOUL_CHARGED -> how many charged players
  std::smatch mm;
  for (std::size_t i = 0; i < rcl.size(); ++i) {
    if (std::regex_search(rcl[i], mm, card_re)) {
      ++yellows;
      // From the card on, the player's rcg state carries YELLOW_CARD.
      const std::string head = "(show " + std::to_string(std::stoi(mm[1]) + 1) + " ";
      for (const std::string& l : rcg)
        if (l.rfind(head, 0) == 0) {
          const Show s = parse_show(l);
          const auto it = s.players.find({mm[2].str()[0], std::stoi(mm[3])});
          if (it != s.players.end() && (it->second.state & kYellow)) ++yellow_flags;
          break;
        }
      continue;
    }
    if (!std::regex_search(rcl[i], mm, foul_re)) continue;
    ++fouls;
    const int t = std::stoi(mm[1]);
    const char side = mm[3].str()[0];
    const std::string team = side == 'l' ? "HELIOS_A" : "HELIOS_B";
    // The tackle that was called: the last command line of the fouling side before the call.
    for (std::size_t j = i; j-- > 0 && rcl[j].rfind(std::to_string(t) + ",", 0) == 0;) {
      if (rcl[j].find("Recv " + team + "_") != std::string::npos &&
          rcl[j].find("(tackle ") != std::string::npos) {
        ++with_tackle_cmd;
        if (std::regex_search(rcl[j], std::regex(R"(\(tackle [-\d.e]+ (on|true)\))"))) ++intentional;
        break;
      }
    }
    // The first show after "(playmode T foul_charge_X)": a tackling player of the fouling side
    // within a step of the ball (placed at its position, at rest), and the charged opponents.
    const std::string pm = "(playmode " + std::to_string(t) + " foul_charge_" + side + ")";
    std::size_t k = 0;
    while (k < rcg.size() && rcg[k] != pm) ++k;
    ASSERT_LT(k + 1, rcg.size()) << pm;
    const Show s = parse_show(rcg[k + 1]);
    EXPECT_EQ(s.bvx, 0.0);
    EXPECT_EQ(s.bvy, 0.0);
    double best = 1e9;
    for (const auto& [id, p] : s.players) {
      if (id.first == side && (p.state & kTackle)) best = std::min(best, std::hypot(p.x - s.bx, p.y - s.by));
      if (id.first != side && (p.state & kFoulCharged)) {
        ++charged_seen;
        // The bit stays for foul_cycles (5) shows.
        int shows = 0;
        for (std::size_t n = k + 1; n < rcg.size(); ++n) {
          if (rcg[n].rfind("(show ", 0) != 0) continue;
          const Show later = parse_show(rcg[n]);
          const auto it = later.players.find(id);
          if (it == later.players.end() || !(it->second.state & kFoulCharged)) break;
          ++shows;
        }
        charged_shows[shows]++;
      }
    }
    if (best < 1.5) ++tackler_near;
    // The next play mode: the other side's free kick 31 stoppage cycles later, at T+1.
    for (std::size_t n = k + 1; n < rcg.size(); ++n) {
      if (rcg[n].rfind("(playmode ", 0) != 0) continue;
      const std::string want = std::string("free_kick_") + (side == 'l' ? 'r' : 'l');
      if (rcg[n] == "(playmode " + std::to_string(t + 1) + " " + want + ")" ||
          rcg[n] == "(playmode " + std::to_string(t + 1) + " indirect_" + want + ")")
        ++free_kicks;
      break;
    }
  }
  std::printf(
      "real log: %d fouls, %d after a tackle of the fouling side (%d intentional), %d with the "
      "tackler near the placed ball, %d charged opponents, %d free kicks at T+1; %d yellow cards, "
      "%d shown in the rcg\n",
      fouls, with_tackle_cmd, intentional, tackler_near, charged_seen, free_kicks, yellows, yellow_flags);
  EXPECT_EQ(fouls, 14);
  EXPECT_EQ(with_tackle_cmd, fouls);
  EXPECT_EQ(tackler_near, fouls);
  EXPECT_EQ(free_kicks, fouls);
  EXPECT_EQ(yellows, 2);
  EXPECT_EQ(yellow_flags, yellows);
  // Every intentional foul charges the opponent that had the ball (FOUL_CHARGED in the rcg), for
  // foul_cycles shows.
  EXPECT_GE(charged_seen, intentional);
  for (const auto& [shows, n] : charged_shows) {
    std::printf("  %d charged players flagged in %d shows\n", n, shows);
    EXPECT_EQ(shows, ServerParams{}.foul_cycles);
  }
}

}  // namespace
}  // namespace unison::server
