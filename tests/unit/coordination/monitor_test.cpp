// Stuck detection with Δ, dead teammates, the speaking schedule, the say's stuck flag.
#include <gtest/gtest.h>

#include "unison/coordination/monitor.hpp"
#include "unison/worldmodel/say_codec.hpp"

namespace unison::coordination {
namespace {

predictor::Dynamics load_delta() {
  auto d = predictor::Dynamics::load(std::string(UNISON_SOURCE_DIR) + "/learning/models/dynamics.nn",
                                     ServerParams{}, PlayerType{});
  if (!d) throw std::runtime_error(d.error().to_string());
  return std::move(*d);
}

TEST(StuckDetector, CommandedMotionThatDoesNotHappenMeansStuck) {
  const auto delta = load_delta();
  const PlayerType type{};
  StuckDetector s;
  predictor::MotionState st{{0.0, 0.0}, {0.3, 0.0}, Angle{}};
  const std::optional<BodyCommand> dash = BodyCommand{Dash{100.0}};
  // Δ predicts ~0.5 m/cycle after a full dash from 0.3 m/cycle; we observe almost nothing.
  const auto pred = delta.predict(st, 1.0, dash, type);
  EXPECT_GT(pred.vel.x, 0.35);
  int cycles = 0;
  while (!s.stuck() && cycles < 20) {
    predictor::MotionState obs{st.pos, {0.02, 0.0}, st.body};
    s.update(delta, st, 1.0, dash, obs, type);
    ++cycles;
  }
  EXPECT_TRUE(s.stuck());
  EXPECT_EQ(cycles, StuckParams{}.cycles_to_stuck);
  // Moving as predicted again frees it.
  int free_cycles = 0;
  while (s.stuck() && free_cycles < 20) {
    s.update(delta, st, 1.0, dash, delta.predict(st, 1.0, dash, type), type);
    ++free_cycles;
  }
  EXPECT_FALSE(s.stuck());
  EXPECT_EQ(free_cycles, StuckParams{}.cycles_to_free);
  std::printf("stuck after %d cycles of blocked dashes, free after %d cycles of motion as Δ predicts\n",
              cycles, free_cycles);
}

TEST(StuckDetector, NoCommandedMotionIsNoEvidence) {
  const auto delta = load_delta();
  StuckDetector s;
  predictor::MotionState st{{0.0, 0.0}, {}, Angle{}};
  for (int i = 0; i < 30; ++i) s.update(delta, st, 1.0, BodyCommand{Turn{30.0}}, st, PlayerType{});
  EXPECT_FALSE(s.stuck());
  for (int i = 0; i < 30; ++i) s.update(delta, st, 1.0, std::nullopt, st, PlayerType{});
  EXPECT_FALSE(s.stuck());
  // Running normally: never stuck.
  const std::optional<BodyCommand> dash = BodyCommand{Dash{100.0}};
  for (int i = 0; i < 50; ++i) {
    const auto next = delta.predict(st, 1.0, dash, PlayerType{});
    s.update(delta, st, 1.0, dash, next, PlayerType{});
    st = next;
  }
  EXPECT_FALSE(s.stuck());
}

TEST(DeadDetector, StillAndSilentIsDeadMovingAgainIsAlive) {
  DeadParams p;
  DeadDetector d(p);
  long now = 0;
  for (; now < p.silent_cycles + 5; ++now) {
    d.tick();
    d.observe_seen(5, {10.0, 3.0}, d.now());              // 5 stands still
    d.observe_seen(6, {10.0 + now * 0.3, 3.0}, d.now());  // 6 runs
    if (now % 20 == 0) d.observe_heard(7, d.now());       // 7 stands but talks
    d.observe_seen(7, {0.0, 0.0}, d.now());
  }
  EXPECT_TRUE(d.dead(5));
  EXPECT_FALSE(d.dead(6));
  EXPECT_FALSE(d.dead(7));
  EXPECT_FALSE(d.dead(8));  // never seen: no evidence either way
  EXPECT_EQ(d.dead_list(), std::vector<Unum>{5});
  d.tick();
  d.observe_seen(5, {14.0, 3.0}, d.now());  // 5 moves again
  EXPECT_FALSE(d.dead(5));
}

TEST(SpeakSchedule, TheBallHandlerTwoCyclesOfThreeOneRoundRobinSpeakerOnTheThird) {
  int checked = 0;
  for (Cycle t = 1; t < 200; ++t) {
    int speakers = 0;
    for (Unum u = 1; u <= kMaxPlayers; ++u) speakers += speaks_now(t, u, u == 7);
    EXPECT_EQ(speakers, 1) << t;
    if (t % 3 != 0) {
      EXPECT_TRUE(speaks_now(t, 7, true));
    }
    ++checked;
  }
  // Everybody gets its turn within 33 cycles.
  for (Unum u = 1; u <= kMaxPlayers; ++u) {
    bool spoke = false;
    for (Cycle t = 100; t < 133; ++t) spoke = spoke || speaks_now(t, u, false);
    EXPECT_TRUE(spoke) << u;
  }
  std::printf("%d cycles: exactly one speaker each\n", checked);
}

TEST(SpeakSchedule, WithoutABallHandlerEveryCycleHasOneSpeakerAndEachTurnComesWithinElevenCycles) {
  for (Cycle t = 1; t < 200; ++t) {
    int speakers = 0;
    for (Unum u = 1; u <= kMaxPlayers; ++u) speakers += speaks_now(t, u, false, false);
    EXPECT_EQ(speakers, 1) << t;
  }
  for (Unum u = 1; u <= kMaxPlayers; ++u) {
    bool spoke = false;
    for (Cycle t = 100; t < 100 + kMaxPlayers; ++t) spoke = spoke || speaks_now(t, u, false, false);
    EXPECT_TRUE(spoke) << u;
  }
}

TEST(SayCodec, StuckFlagRoundTripsWithinTenCharacters) {
  for (bool stuck : {false, true}) {
    for (bool ball : {false, true}) {
      TeamSay s{{10.2, -5.4}, std::nullopt, std::nullopt, stuck};
      if (ball) {
        s.ball = Vec2{3.0, 4.0};
        s.ball_vel = Vec2{0.5, -0.3};
      }
      const std::string text = encode_say(s);
      EXPECT_LE(text.size(), 10u);
      const auto back = decode_say(text);
      ASSERT_TRUE(back) << text;
      EXPECT_EQ(back->stuck, stuck);
      EXPECT_EQ(back->ball.has_value(), ball);
      EXPECT_NEAR(back->sender_pos.x, 10.2, 0.11);
    }
  }
}

TEST(KickedBall, ATacklesSaidBallIsTheSuccessfulTacklesStep) {
  const ServerParams sp{};
  const PlayerType type{};
  PlayerState self;
  self.pos = {10.0, 5.0};
  self.body = Angle::deg(0.0);
  const BallState ball{{10.8, 5.1}, {0.0, 0.0}, {}};  // in front: a near certain tackle
  const auto k = ball_after_own_tackle(self, ball, Tackle{30.0, false}, type, sp);
  ASSERT_TRUE(k.has_value());
  EXPECT_TRUE(k->leaves);
  EXPECT_EQ(k->said.pos, ball.pos);
  PlayerState p = self;
  BallState truth = ball;
  ZeroNoiseRng rng;
  ASSERT_TRUE(
      sim::apply_tackle(p, truth, Tackle{30.0, false}, false, type, sp, PlayMode::PlayOn, rng).ball_pushed);
  sim::move_ball(truth, sp, rng);
  EXPECT_NEAR((ball.pos + k->said.vel).dist(truth.pos), 0.0, 1e-9);
  EXPECT_GT(k->said.vel.length(), 0.5);
  // Far behind the tackler: it cannot succeed, nothing to say.
  EXPECT_FALSE(ball_after_own_tackle(self, BallState{{7.0, 5.0}, {}, {}}, Tackle{0.0, false}, type, sp));
}

}  // namespace
}  // namespace unison::coordination

namespace unison {
namespace {

TEST(SayCodec, IntentRoundTripsInTheTenthCharacter) {
  int checked = 0;
  for (bool ball : {false, true}) {
    for (int kind = 0; kind < 4; ++kind) {
      TeamSay s{{-20.4, 13.2}, std::nullopt, std::nullopt, kind == 3};
      if (ball) {
        s.ball = Vec2{5.0, -6.2};
        s.ball_vel = Vec2{1.2, -0.4};
      }
      SayIntent in;
      if (kind == 1) {
        in.handling = true;
        in.cost = 17;
      } else if (kind == 2) {
        in.handling = true;
        in.pass_to = Unum{11};
      }
      s.intent = in;
      const std::string text = encode_say(s);
      EXPECT_LE(text.size(), 10u);
      const auto d = decode_say(text);
      ASSERT_TRUE(d) << text;
      EXPECT_LT(d->sender_pos.dist(s.sender_pos), 0.11) << text;
      EXPECT_EQ(d->ball.has_value(), ball);
      if (ball) {
        EXPECT_LT(d->ball->dist(*s.ball), 0.11);
        EXPECT_LT(d->ball_vel->dist(*s.ball_vel), 0.051);
      }
      EXPECT_EQ(d->stuck, s.stuck);
      EXPECT_EQ(d->intent, s.intent) << text;
      ++checked;
    }
  }
  // Costs are capped; messages without the intent still decode (intent nullopt).
  TeamSay big{{0, 0}, std::nullopt, std::nullopt, false, SayIntent{true, 500, std::nullopt}};
  EXPECT_EQ(decode_say(encode_say(big))->intent->cost, kSayIntentMaxCost);
  TeamSay none{{1, 2}, Vec2{3, 4}, Vec2{0, 0}, false};
  EXPECT_FALSE(decode_say(encode_say(none))->intent);
  EXPECT_FALSE(decode_say("v000("));
  std::printf("%d messages with intents round-tripped\n", checked);
}

}  // namespace
}  // namespace unison

// ------------------------------------------------------------------ the kicker's said ball
#include "unison/base/rng.hpp"
#include "unison/sim/physics.hpp"

namespace unison::coordination {
namespace {

TEST(KickedBall, TheListenersStepOfTheSaidBallIsTheKickedBallsStep) {
  // The listener moves the said ball one free step (world_model's heard ball): that must give the
  // ball the kick makes, for kicks that play it away and for a soft one that keeps it at the foot.
  const ServerParams sp{};
  const PlayerType type{};
  PlayerState self;
  self.pos = {10.0, 5.0};
  self.body = Angle::deg(30.0);
  int checked = 0, away = 0;
  for (double power : {5.0, 40.0, 100.0})
    for (double dir : {-60.0, 0.0, 45.0}) {
      const BallState ball{{10.4, 5.3}, {0.1, -0.05}, {}};
      const auto k = ball_after_own_kick(self, ball, Kick{power, dir}, type, sp);
      ASSERT_TRUE(k.has_value());
      EXPECT_EQ(k->said.pos, ball.pos);
      // The truth: the kick, noise-free, then one step.
      PlayerState p = self;
      BallState truth = ball;
      ZeroNoiseRng rng;
      sim::apply_kick(p, truth, Kick{power, dir}, type, sp, PlayMode::PlayOn, rng);
      sim::move_ball(truth, sp, rng);
      BallState heard{k->said.pos, k->said.vel, {}};
      sim::move_ball(heard, sp, rng);
      EXPECT_NEAR(heard.pos.dist(truth.pos), 0.0, 1e-9) << power << " " << dir;
      EXPECT_NEAR(heard.vel.dist(truth.vel), 0.0, 1e-9) << power << " " << dir;
      if (power >= 100.0) {
        EXPECT_TRUE(k->leaves) << dir;
      }
      if (power <= 5.0) {
        EXPECT_FALSE(k->leaves) << dir;
      }
      away += k->leaves;
      ++checked;
    }
  // Out of reach: no kick, nothing to say.
  EXPECT_FALSE(ball_after_own_kick(self, BallState{{14.0, 5.0}, {}, {}}, Kick{100, 0}, type, sp).has_value());
  std::printf("kicked-ball says checked: %d kicks, %d play the ball away\n", checked, away);
}

}  // namespace
}  // namespace unison::coordination
