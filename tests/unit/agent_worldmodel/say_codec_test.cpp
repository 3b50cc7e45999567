#include <gtest/gtest.h>

#include "unison/base/rng.hpp"
#include "unison/worldmodel/say_codec.hpp"

namespace unison {
namespace {

TEST(SayCodec, RoundTripWithinTheGrid) {
  SeededRng rng(7);
  int n = 0;
  for (int i = 0; i < 2000; ++i) {
    TeamSay s;
    s.sender_pos = {rng.uniform(-55, 55), rng.uniform(-37, 37)};
    if (i % 3) {
      s.ball = Vec2{rng.uniform(-55, 55), rng.uniform(-37, 37)};
      s.ball_vel = Vec2{rng.uniform(-2.9, 2.9), rng.uniform(-2.9, 2.9)};
    }
    const std::string t = encode_say(s);
    ASSERT_LE(t.size(), 10u);
    for (char c : t)
      ASSERT_TRUE(std::isalnum(static_cast<unsigned char>(c)) ||
                  std::string("-.+*/?<>_").find(c) != std::string::npos);
    const auto d = decode_say(t);
    ASSERT_TRUE(d) << t;
    EXPECT_LE(d->sender_pos.dist(s.sender_pos), 0.15);
    ASSERT_EQ(d->ball.has_value(), s.ball.has_value());
    if (s.ball) {
      EXPECT_LE(d->ball->dist(*s.ball), 0.15);
      EXPECT_LE(d->ball_vel->dist(*s.ball_vel), 0.075);
    }
    ++n;
  }
  EXPECT_FALSE(decode_say("RCdb"));
  EXPECT_FALSE(decode_say("u(((((((("));
  std::printf("say codec: %d random round trips within 0.15 m / 0.075 m/cycle\n", n);
}

TEST(SayCodec, AHandoffKeepsItsReceiverAndNeedsOne) {
  TeamSay s{{-10.0, 5.0}, Vec2{-9.5, 5.2}, Vec2{2.0, -0.4}, false, SayIntent{true, 0, Unum{7}}, true};
  const std::string t = encode_say(s);
  ASSERT_EQ(t.size(), 10u);
  EXPECT_EQ(t[0], 'h');
  const auto d = decode_say(t);
  ASSERT_TRUE(d);
  EXPECT_TRUE(d->handoff);
  ASSERT_TRUE(d->intent && d->intent->pass_to);
  EXPECT_EQ(*d->intent->pass_to, 7);
  // Without a receiver there is nothing to hand off: said as a plain message.
  s.intent = SayIntent{true, 12, std::nullopt};
  EXPECT_EQ(encode_say(s)[0], 'u');
  EXPECT_FALSE(decode_say(encode_say(s))->handoff);
  // A handoff header with a plain claim is not one of our messages.
  std::string bad = encode_say(s);
  bad[0] = 'h';
  EXPECT_FALSE(decode_say(bad));
  EXPECT_FALSE(decode_say(""));
}

}  // namespace
}  // namespace unison
