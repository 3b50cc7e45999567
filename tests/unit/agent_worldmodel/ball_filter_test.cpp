// The ball filter against known truth: scenarios stepped by the server's own Match (core/sim
// physics with ball_rand on) and observed through its sensors (server/sensors.hpp: the v18
// quantisation of distances, whole-degree directions, dist_chg/dir_chg quantisation, the
// fuller-information distances), fed to a WorldModel as the messages a client would parse.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <functional>
#include <memory>
#include <optional>
#include <vector>

#include "unison/base/rng.hpp"
#include "unison/server/match.hpp"
#include "unison/server/sensors.hpp"
#include "unison/worldmodel/say_codec.hpp"
#include "unison/worldmodel/world_model.hpp"

namespace unison {
namespace {

struct Errors {
  std::vector<double> pos, vel, raw_pos;
  [[nodiscard]] static double mean(const std::vector<double>& v) {
    double s = 0;
    for (double x : v) s += x;
    return v.empty() ? 0.0 : s / static_cast<double>(v.size());
  }
};

struct Scenario {
  Vec2 observer{-10.0, 0.0};
  Angle body{};
  ViewWidth width = ViewWidth::Normal;
  int version = 18;
  bool gaussian = false;
  Vec2 ball{10.0, -5.0};
  Vec2 ball_vel{};
  int cycles = 40;
  int skip = 4;  ///< cycles not measured at the start (before the first sightings)
  /// Called before each step with the cycle index: may kick the ball (set its velocity) or
  /// return a command for the observer.
  std::function<std::optional<BodyCommand>(int, server::Match&)> before_step{};
  /// Called after the step's sense_body, before its see: a teammate's say heard this cycle.
  std::function<std::optional<protocol::Hear>(int, const server::Match&)> hear{};
  /// Changes the observer's world-model configuration (variants of the estimator).
  std::function<void(WorldModelConfig&)> configure{};
};

/// Runs one scenario; errors of every cycle after `skip` (seen or predicted).
Errors run(const Scenario& sc, std::uint64_t seed, WorldModel* out = nullptr) {
  SeededRng rng(seed);
  server::Match m(ServerParams{}, rng);
  m.change_mode(PlayMode::PlayOn);
  PlayerState& me = m.add_player(PlayerId{Side::Left, 7}, false);
  me.pos = sc.observer;
  me.body = sc.body;
  m.ball().pos = sc.ball;
  m.ball().vel = sc.ball_vel;
  server::SensorState s;
  s.version = sc.version;
  s.synch_see = true;
  s.width = sc.width;
  s.gaussian = sc.gaussian;
  WorldModelConfig cfg;
  cfg.protocol_version = sc.version;
  cfg.gaussian_see = sc.gaussian;
  if (sc.configure) sc.configure(cfg);
  WorldModel wm(cfg);
  wm.set_team_name("Unison");
  wm.set_identity(Side::Left, 7, false);
  protocol::Hear play_on;
  play_on.message = "play_on";
  play_on.quoted = false;
  wm.on_hear(play_on);
  Errors e;
  const int every = server::see_interval_steps(sc.width);
  for (int c = 0; c < sc.cycles; ++c) {
    std::optional<BodyCommand> cmd;
    if (sc.before_step) cmd = sc.before_step(c, m);
    if (cmd) m.apply_command(PlayerId{Side::Left, 7}, *cmd);
    wm.on_commands_sent(cmd, std::nullopt);
    m.step();
    PlayerState& p = *m.player(PlayerId{Side::Left, 7});
    wm.on_sense_body(server::make_sense_body(m, p, s));
    if (sc.hear)
      if (auto h = sc.hear(c, m)) wm.on_hear(*h);
    if (c % every == 0) {
      const auto see = server::make_see(m, p, s, rng);
      wm.on_see(see);
      for (const auto& o : see.objects)
        if (o.name.kind == protocol::ObjectKind::Ball && o.dist && c >= sc.skip)
          e.raw_pos.push_back(
              (p.pos + Vec2::polar(*o.dist, p.body + p.neck + Angle::deg(o.dir))).dist(m.ball().pos));
    }
    if (c < sc.skip) continue;
    const auto& b = wm.ball();
    if (!b.known) continue;
    e.pos.push_back(b.state.pos.dist(m.ball().pos));
    e.vel.push_back(b.state.vel.dist(m.ball().vel));
  }
  if (out) *out = wm;
  return e;
}

/// Mean over several seeds (the noise of the server and of the sensors changes with the seed).
struct Summary {
  double pos = 0, vel = 0, raw = 0;
  std::size_t n = 0;
};
Summary run_seeds(const Scenario& sc, int seeds) {
  Summary s;
  Errors all;
  for (int i = 0; i < seeds; ++i) {
    Errors e = run(sc, 100 + static_cast<std::uint64_t>(i));
    all.pos.insert(all.pos.end(), e.pos.begin(), e.pos.end());
    all.vel.insert(all.vel.end(), e.vel.begin(), e.vel.end());
    all.raw_pos.insert(all.raw_pos.end(), e.raw_pos.begin(), e.raw_pos.end());
  }
  s.pos = Errors::mean(all.pos);
  s.vel = Errors::mean(all.vel);
  s.raw = Errors::mean(all.raw_pos);
  s.n = all.pos.size();
  return s;
}

TEST(BallFilter, RollingBallNearWithDistChg) {
  // 15-20 m away, rolling across the view at 1.2 m/cycle: dist_chg/dir_chg are always given.
  Scenario sc;
  sc.ball = Vec2{5.0, -8.0};
  sc.ball_vel = Vec2{0.2, 1.2};
  sc.cycles = 30;
  const Summary s = run_seeds(sc, 20);
  std::printf("[ rolling near ] %zu cycles: pos %.3f m (raw sighting %.3f m), vel %.3f m/cycle\n", s.n, s.pos,
              s.raw, s.vel);
  ASSERT_GT(s.n, 400u);
  EXPECT_LT(s.pos, 0.25);
  EXPECT_LT(s.pos, 0.6 * s.raw);
  EXPECT_LT(s.vel, 0.05);
}

TEST(BallFilter, RollingBallFarWithoutVelocityIsFilteredFromSuccessivePositions) {
  // 40-45 m away: no dist_chg (beyond ball_vel_too_far_length), positions quantised +-5 %.
  Scenario sc;
  sc.observer = Vec2{-35.0, 10.0};
  sc.ball = Vec2{8.0, -5.0};
  sc.ball_vel = Vec2{0.9, 0.6};
  sc.cycles = 40;
  sc.skip = 10;
  const Summary s = run_seeds(sc, 20);
  std::printf("[ rolling far ] %zu cycles: pos %.3f m (raw sighting %.3f m), vel %.3f m/cycle\n", s.n, s.pos,
              s.raw, s.vel);
  ASSERT_GT(s.n, 400u);
  EXPECT_LT(s.pos, 0.5 * s.raw);
  EXPECT_LT(s.vel, 0.1);
}

TEST(BallFilter, StoppedBallFarIsAveragedAsTheObserverMoves) {
  // A still ball 30 m away seen while the observer walks: the quantisation errors differ
  // from sighting to sighting, the filter averages them.
  Scenario sc;
  sc.observer = Vec2{-25.0, 15.0};
  sc.ball = Vec2{5.0, 5.0};
  sc.cycles = 60;
  sc.skip = 10;
  sc.before_step = [](int, server::Match&) -> std::optional<BodyCommand> { return Dash{60.0, 0.0}; };
  const Summary s = run_seeds(sc, 20);
  std::printf(
      "[ still far, observer walking ] %zu cycles: pos %.3f m (raw sighting %.3f m), vel %.3f m/cycle\n", s.n,
      s.pos, s.raw, s.vel);
  EXPECT_LT(s.pos, 0.8 * s.raw);
  EXPECT_LT(s.vel, 0.05);
}

TEST(BallFilter, KickByAnotherIsDetectedAndTheVelocityReset) {
  // Rolling one way, kicked back at cycle 15 (velocity replaced, as a kick does): two sightings
  // later the estimate follows the new motion.
  Scenario sc;
  sc.ball = Vec2{6.0, -6.0};
  sc.ball_vel = Vec2{0.0, 1.0};
  sc.cycles = 40;
  sc.skip = 0;
  sc.before_step = [](int c, server::Match& m) -> std::optional<BodyCommand> {
    if (c == 15) m.ball().vel = Vec2{1.5, -1.0};
    return std::nullopt;
  };
  int resets = 0;
  double after = 0;
  int n_after = 0;
  for (int seed = 0; seed < 20; ++seed) {
    WorldModel wm;
    const Errors e = run(sc, 300 + static_cast<std::uint64_t>(seed), &wm);
    resets += wm.ball().resets;
    for (std::size_t i = 20; i < e.vel.size(); ++i) after += e.vel[i], ++n_after;
  }
  std::printf(
      "[ kick by another ] %d resets over 20 runs; velocity error from 5 cycles after the kick %.3f "
      "m/cycle\n",
      resets, after / n_after);
  EXPECT_GE(resets, 20);
  EXPECT_LE(resets, 30);  // nearly no false alarms
  EXPECT_LT(after / n_after, 0.06);
}

TEST(BallFilter, KickOfAFarBallIsFollowedFromItsDisplacement) {
  // 30-40 m away (dist_chg rarely given): rolling, kicked at cycle 15. Without a velocity in the
  // view, the new velocity comes from the displacement between sightings; within ~10 cycles the
  // estimate follows the new motion again.
  Scenario sc;
  sc.observer = Vec2{-30.0, 0.0};
  sc.ball = Vec2{5.0, -6.0};
  sc.ball_vel = Vec2{0.0, 0.8};
  sc.cycles = 40;
  sc.skip = 0;
  sc.before_step = [](int c, server::Match& m) -> std::optional<BodyCommand> {
    if (c == 15) m.ball().vel = Vec2{0.4, -1.2};
    return std::nullopt;
  };
  double before = 0, after = 0;
  int nb = 0, na = 0;
  for (int seed = 0; seed < 20; ++seed) {
    const Errors e = run(sc, 700 + static_cast<std::uint64_t>(seed));
    for (std::size_t i = 8; i < 15 && i < e.vel.size(); ++i) before += e.vel[i], ++nb;
    for (std::size_t i = 26; i < e.vel.size(); ++i) after += e.vel[i], ++na;
  }
  std::printf("[ far kick ] velocity error before the kick %.3f, from 10 cycles after it %.3f m/cycle\n",
              before / nb, after / na);
  EXPECT_LT(before / nb, 0.1);
  EXPECT_LT(after / na, 0.15);
}

TEST(BallFilter, KickNoiseOfAPlayerAtAFarBallEntersTheSameStepsMove) {
  // 35 m away, an opponent stands at a still ball and passes it at cycle 15 (1.3 m/cycle, mostly
  // across the line of sight). With a tracked player at the ball, a kick's velocity uncertainty
  // enters the move of the same step (as rcssserver applies the kick before moving the ball):
  // the first sighting's displacement then corrects the velocity through the position-velocity
  // correlation, where velocity noise added after the move (the old rule) only widens the next
  // step. Narrow view: a sighting every cycle.
  Scenario sc;
  sc.observer = Vec2{-30.0, 0.0};
  sc.width = ViewWidth::Narrow;
  sc.ball = Vec2{5.0, -6.0};
  sc.cycles = 30;
  sc.skip = 0;
  sc.before_step = [](int c, server::Match& m) -> std::optional<BodyCommand> {
    if (c == 0) m.add_player(PlayerId{Side::Right, 4}, false).pos = Vec2{5.6, -6.2};
    if (c == 15) m.ball().vel = Vec2{-0.4, 1.25};
    return std::nullopt;
  };
  const auto errors = [&](bool before_move) {
    Scenario v = sc;
    v.configure = [=](WorldModelConfig& c) { c.kick_noise_before_move = before_move; };
    double after = 0, before = 0;
    int n = 0, nb = 0;
    for (int seed = 0; seed < 40; ++seed) {
      const Errors e = run(v, 1300 + static_cast<std::uint64_t>(seed));
      for (std::size_t i = 16; i < 21 && i < e.vel.size(); ++i) after += e.vel[i], ++n;
      for (std::size_t i = 8; i < 15 && i < e.vel.size(); ++i) before += e.vel[i], ++nb;
    }
    return std::pair{after / std::max(n, 1), before / std::max(nb, 1)};
  };
  const auto [with, with_before] = errors(true);
  const auto [without, without_before] = errors(false);
  std::printf(
      "[ far pass ] velocity error the 5 cycles after the kick: kick noise before the move %.3f, after it "
      "%.3f "
      "m/cycle; still ball before the kick %.3f / %.3f (40 runs)\n",
      with, without, with_before, without_before);
  EXPECT_LT(with, without - 0.03);
  EXPECT_LT(with_before, 0.02);  // the still ball stays still: no false alarm from the wider covariance
}

TEST(BallFilter, OwnKickIsPredictedWithCoreSim) {
  // The observer kicks a still ball in front of it: the next cycle, before any sighting shows
  // the new motion, the estimate already moves with the kick.
  Scenario sc;
  sc.observer = Vec2{0.0, 0.0};
  sc.ball = Vec2{0.6, 0.0};
  sc.width = ViewWidth::Wide;  // a see every 3 cycles: cycles 1 and 2 after the kick are predicted
  sc.cycles = 3;
  sc.skip = 0;
  sc.before_step = [](int c, server::Match&) -> std::optional<BodyCommand> {
    if (c == 1) return Kick{100.0, 0.0};
    return std::nullopt;
  };
  double vel_after = 0;
  for (int seed = 0; seed < 20; ++seed) {
    const Errors e = run(sc, 500 + static_cast<std::uint64_t>(seed));
    ASSERT_EQ(e.vel.size(), 3u);
    vel_after += e.vel[1] + e.vel[2];  // cycles 1, 2: after the kick, not seen yet
  }
  vel_after /= 40.0;
  std::printf("[ own kick ] velocity error the 2 cycles after our kick, unseen: %.3f m/cycle\n", vel_after);
  EXPECT_LT(vel_after, 0.25);
}

TEST(BallFilter, HeardBallIsWeakerEvidenceAndDoesNotCountAsSeen) {
  // Seen once 20 m away, then the ball is unseen for 5 cycles; a teammate close to it says where
  // it is (kicked meanwhile): the estimate takes the heard ball, but pos_age stays the age of our
  // own sighting (the "seen in the last 3 cycles" statistics must not count it), heard_age = 1.
  Scenario sc;
  sc.ball = Vec2{10.0, 0.0};
  sc.cycles = 1;
  sc.skip = 0;
  WorldModel wm;
  run(sc, 900, &wm);
  ASSERT_TRUE(wm.ball().known);
  ASSERT_EQ(wm.ball().pos_age, 0);
  protocol::SenseBody sb;
  for (int i = 0; i < 5; ++i) {
    sb.time = wm.time() + 1;
    wm.on_sense_body(sb);
  }
  TeamSay say;
  say.sender_pos = Vec2{12.0, 1.0};
  say.ball = Vec2{13.0, 2.0};
  say.ball_vel = Vec2{0.5, 0.0};
  protocol::Hear h;
  h.time = wm.time();
  h.from = protocol::Hear::From::Teammate;
  h.unum = 9;
  h.dir = 10.0;
  h.message = encode_say(say);
  wm.on_hear(h);
  const auto& b = wm.ball();
  std::printf(
      "[ heard ball ] estimate (%.2f, %.2f) v (%.2f, %.2f), pos_age %d heard_age %d info_age %d sigma %.2f\n",
      b.state.pos.x, b.state.pos.y, b.state.vel.x, b.state.vel.y, b.pos_age, b.heard_age, b.info_age(),
      b.pos_sigma);
  EXPECT_EQ(b.pos_age, 5);
  EXPECT_EQ(b.heard_age, 1);
  EXPECT_EQ(b.info_age(), 1);
  EXPECT_NEAR(b.state.pos.x, 13.5, 0.3);  // moved one step with its velocity (said last cycle)
  EXPECT_NEAR(b.state.pos.y, 2.0, 0.3);
  EXPECT_TRUE(b.from_heard);
}

/// A teammate's say as the listener receives it at `time`.
protocol::Hear teammate_hear(Cycle time, Unum unum, const TeamSay& say) {
  protocol::Hear h;
  h.time = time;
  h.from = protocol::Hear::From::Teammate;
  h.unum = unum;
  h.dir = 0.0;
  h.message = encode_say(say);
  return h;
}

TEST(BallFilter, StaleHeardBallDoesNotOverwriteAKickWeMeasured) {
  // 12-18 m away (dist_chg always given) the observer sees a kick by another player; the next cycle
  // a teammate 3 m from the ball (not at it: not the kicker) says what it believed before the
  // kick. Both saw the ball last cycle, but we measured the new velocity: ours must stand.
  Scenario sc;
  sc.observer = Vec2{-10.0, 0.0};
  sc.ball = Vec2{8.0, -6.0};
  sc.ball_vel = Vec2{0.0, 0.3};
  sc.cycles = 19;  // normal view: a see every 2nd cycle, the last at cycle 18 (after the kick)
  sc.skip = 0;
  sc.before_step = [](int c, server::Match& m) -> std::optional<BodyCommand> {
    if (c == 17) m.ball().vel = Vec2{-1.5, 1.0};
    return std::nullopt;
  };
  int kept = 0, replaced_before = 0;
  double err = 0.0;
  for (int seed = 0; seed < 20; ++seed) {
    WorldModel wm;
    run(sc, 1100 + static_cast<std::uint64_t>(seed), &wm);
    protocol::SenseBody sb;
    sb.time = wm.time() + 1;
    wm.on_sense_body(sb);
    const Vec2 v_own = wm.ball().state.vel;
    // The old belief: still rolling slowly, where the ball would be without the kick.
    TeamSay say;
    say.ball = wm.ball().state.pos - wm.ball().state.vel * 3.0 + Vec2{0.0, 0.3} * 3.0;
    say.ball_vel = Vec2{0.0, 0.3 * 0.94};
    say.sender_pos = *say.ball + Vec2{3.0, 0.0};
    if (wm.ball().pos_sigma > 0.03 * 3.0 + 0.1) ++replaced_before;  // the old rule's "better"
    wm.on_hear(teammate_hear(wm.time(), 9, say));
    if (!wm.ball().from_heard) ++kept;
    err += wm.ball().state.vel.dist(v_own);
  }
  std::printf(
      "[ stale heard ball ] own estimate kept %d/20 (the old rule would have replaced it %d/20), "
      "mean velocity change %.3f m/cycle\n",
      kept, replaced_before, err / 20.0);
  EXPECT_EQ(kept, 20);
  EXPECT_LT(err / 20.0, 0.1);
}

TEST(BallFilter, HeardKickOfAFarBallIsKeptThroughOurNextSightings) {
  // A still ball 35 m away (no dist_chg at that distance most of the time); a teammate at the
  // ball kicks it and says the ball it sends (coordination::ball_after_own_kick: the position
  // before the kick and the step's velocity), heard the next cycle before our own sighting.
  // The velocity must come from the say (our far sightings only see a displacement with +-5 %
  // radial noise) and survive the sightings that follow; without the say it is much worse.
  const Vec2 kick_vel{1.2, 1.6};  // towards/across the observer's line of sight
  const auto scenario = [&](bool say) {
    Scenario sc;
    sc.observer = Vec2{-30.0, -5.0};
    sc.ball = Vec2{5.0, -8.0};
    sc.cycles = 26;
    sc.skip = 0;
    auto pre = std::make_shared<Vec2>();
    sc.before_step = [pre, kick_vel](int c, server::Match& m) -> std::optional<BodyCommand> {
      if (c == 15) {
        *pre = m.ball().pos;
        m.ball().vel = kick_vel;
      }
      return std::nullopt;
    };
    if (say)
      sc.hear = [pre, kick_vel](int c, const server::Match& m) -> std::optional<protocol::Hear> {
        if (c != 15) return std::nullopt;
        TeamSay s;
        s.ball = *pre;
        s.ball_vel = kick_vel;
        s.sender_pos = *pre - Vec2{0.6, 0.0};
        return teammate_hear(m.time(), 9, s);
      };
    return sc;
  };
  double with = 0.0, without = 0.0;
  int n = 0;
  for (int seed = 0; seed < 20; ++seed) {
    const Errors a = run(scenario(true), 1300 + static_cast<std::uint64_t>(seed));
    const Errors b = run(scenario(false), 1300 + static_cast<std::uint64_t>(seed));
    for (std::size_t i = 15; i < a.vel.size() && i < b.vel.size(); ++i)
      with += a.vel[i], without += b.vel[i], ++n;
  }
  std::printf(
      "[ heard far kick ] velocity error the 10 cycles after the kick: with the kicker's say %.3f, "
      "without %.3f m/cycle (%d cycles)\n",
      with / n, without / n, n);
  ASSERT_GT(n, 150);
  EXPECT_LT(with / n, 0.1);
  EXPECT_LT(with / n, 0.5 * without / n);
}

TEST(BallFilter, InconsistentHeardBallOfANearerSpeakerReplacesAConfidentEstimate) {
  // A still ball 20 m away, seen for 40 cycles, then unseen; a teammate 2 m from it says it where
  // it is: fused, a confident estimate (sigma ~0.1 m). The next cycle a second teammate, 7 m from
  // the ball, says it 3 m away, rolling (it saw a kick the first say predates). Its sigma
  // (0.1 + 0.01 * 7.2 m) is larger than ours, so the sigmas alone keep the stale ball; the speaker,
  // ~3x nearer the ball than we are, replaces it.
  Scenario sc;
  sc.observer = Vec2{-15.0, -1.0};
  sc.width = ViewWidth::Narrow;
  sc.ball = Vec2{5.0, -1.0};
  sc.cycles = 40;
  const auto heard_after = [&](double factor) {
    Scenario v = sc;
    v.configure = [=](WorldModelConfig& c) { c.heard_nearer_factor = factor; };
    WorldModel wm;
    run(v, 1400, &wm);
    protocol::SenseBody sb;
    sb.time = wm.time() + 1;
    wm.on_sense_body(sb);
    TeamSay a;
    a.sender_pos = Vec2{7.0, -1.0};  // outside kick reach: no kick noise from its track
    a.ball = Vec2{5.0, -1.0};
    a.ball_vel = Vec2{0.0, 0.0};
    wm.on_hear(teammate_hear(wm.time(), 9, a));
    sb.time = wm.time() + 1;
    wm.on_sense_body(sb);
    const double sigma = wm.ball().pos_sigma;
    TeamSay b;
    b.sender_pos = Vec2{-1.0, -8.0};
    b.ball = Vec2{5.0, -4.0};
    b.ball_vel = Vec2{0.0, -1.0};
    wm.on_hear(teammate_hear(wm.time(), 10, b));
    return std::pair{wm.ball(), sigma};
  };
  const auto [with, sigma] = heard_after(1.2);
  const auto [without, sigma0] = heard_after(0.0);
  std::printf(
      "[ nearer speaker ] our sigma %.2f m before the second say; estimate (%.2f, %.2f) with the rule, "
      "(%.2f, %.2f) without\n",
      sigma, with.state.pos.x, with.state.pos.y, without.state.pos.x, without.state.pos.y);
  ASSERT_LT(sigma, 0.1 + 0.01 * 7.2);       // the sigmas alone would keep ours
  EXPECT_NEAR(with.state.pos.x, 5.0, 0.2);  // the second say moved one step to now
  EXPECT_NEAR(with.state.pos.y, -5.0, 0.2);
  EXPECT_TRUE(with.from_heard);
  EXPECT_NEAR(without.state.pos.y, -1.0, 0.3);
}

TEST(BallFilter, GaussianSeeProtocol19) {
  Scenario sc;
  sc.version = 19;
  sc.gaussian = true;
  sc.observer = Vec2{-25.0, 5.0};
  sc.ball = Vec2{5.0, -5.0};
  sc.ball_vel = Vec2{0.6, 0.6};
  sc.cycles = 40;
  sc.skip = 10;
  const Summary s = run_seeds(sc, 20);
  std::printf("[ v19 gaussian_see ] %zu cycles: pos %.3f m (raw sighting %.3f m), vel %.3f m/cycle\n", s.n,
              s.pos, s.raw, s.vel);
  EXPECT_LT(s.pos, s.raw);
  EXPECT_LT(s.vel, 0.1);
}

TEST(BallFilter, AStoppageStopsTheBallWhereTheRefereePlacesIt) {
  // A ball rolling fast towards the right corner, seen for 12 cycles from 20 m. Then the referee
  // announces a stoppage: rcssserver places the ball at rest, so the estimate stops too (at the
  // spot the mode gives), instead of flying on through the set play.
  Scenario sc;
  sc.observer = Vec2{30.0, 15.0};
  sc.ball = Vec2{40.0, 20.0};
  sc.ball_vel = Vec2{1.2, 1.0};
  sc.cycles = 12;
  WorldModel flying;
  run(sc, 7, &flying);
  ASSERT_TRUE(flying.ball().known);
  ASSERT_GT(flying.ball().state.vel.length(), 0.8);
  const auto after = [&](const char* referee) {
    WorldModel wm = flying;
    protocol::Hear h;
    h.message = referee;
    h.quoted = false;
    wm.on_hear(h);
    return wm.ball();
  };
  const auto corner = after("corner_kick_l");
  EXPECT_LT(corner.state.vel.length(), 1e-9);
  EXPECT_LT(corner.vel_sigma, 0.02);
  EXPECT_LT(corner.state.pos.dist(Pitch::corner_kick_spot({1.0, 1.0}, ServerParams{}.ckick_margin)), 1e-9);
  const auto goal_kick = after("goal_kick_r");
  EXPECT_LT(goal_kick.state.pos.dist(Vec2{47.0, 9.16}), 1e-9);
  const auto kick_in = after("kick_in_r");
  EXPECT_DOUBLE_EQ(kick_in.state.pos.y, Pitch::kHalfWidth);
  EXPECT_NEAR(kick_in.state.pos.x, flying.ball().state.pos.x, 1e-9);
  // A foul's (or a catch's) free kick: at rest where it is.
  const auto foul = after("foul_charge_l");
  EXPECT_LT(foul.state.vel.length(), 1e-9);
  EXPECT_LT(foul.state.pos.dist(flying.ball().state.pos), 1e-9);
  EXPECT_LT(after("kick_off_r").state.pos.length(), 1e-9);
  // play_on changes nothing.
  EXPECT_LT(after("play_on").state.vel.dist(flying.ball().state.vel), 1e-9);
}

}  // namespace
}  // namespace unison
