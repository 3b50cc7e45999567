// ServerParams / PlayerType defaults: rcssserver 19.0.0's values (serverparam.cpp, heteroplayer.cpp).
#include <gtest/gtest.h>

#include "unison/model/params.hpp"

namespace unison {
namespace {

TEST(ServerParams, Rcssserver19Defaults) {
  const ServerParams sp;
  EXPECT_DOUBLE_EQ(sp.goal_width, 14.02);
  EXPECT_DOUBLE_EQ(sp.ball_decay, 0.94);
  EXPECT_DOUBLE_EQ(sp.player_decay, 0.4);
  EXPECT_DOUBLE_EQ(sp.kickable_margin, 0.7);
  EXPECT_DOUBLE_EQ(sp.visible_angle, 90.0);
  EXPECT_DOUBLE_EQ(sp.quantize_step_l, 0.01);
  EXPECT_DOUBLE_EQ(sp.stamina_max, 8000.0);
  EXPECT_EQ(sp.half_time, 300);
  EXPECT_EQ(sp.simulator_step, 100);
  EXPECT_EQ(sp.half_time_cycles(), 3000);
  EXPECT_EQ(sp.extra_half_time_cycles(), 1000);
  EXPECT_FALSE(sp.synch_mode);
  EXPECT_EQ(ServerParams::kPitchLength, 105.0);
  EXPECT_EQ(ServerParams::kPitchWidth, 68.0);
}

TEST(ServerParams, ForEachVisitsEveryFieldInOrder) {
  const ServerParams sp;
  int n = 0;
  std::string first, last;
  sp.for_each([&](std::string_view name, const auto&) {
    if (n == 0) first = name;
    last = name;
    ++n;
  });
  EXPECT_EQ(first, "audio_cut_dist");
  EXPECT_EQ(last, "wind_random");
  EXPECT_GT(n, 200);
}

TEST(PlayerType, DefaultTypeCopiesTheServerParams) {
  ServerParams sp;
  const PlayerType t0 = PlayerType::default_type(sp);
  EXPECT_EQ(t0, PlayerType{});  // the struct defaults are type 0 of the default server
  EXPECT_DOUBLE_EQ(t0.kickable_area(sp.ball_size), 0.3 + 0.7 + 0.085);
  // 100 * 0.006 * 1.0 / (1 - 0.4) = 1.0 < player_speed_max 1.05
  EXPECT_NEAR(t0.real_speed_max(sp.max_dash_power), 1.0, 1e-12);
  sp.player_decay = 0.5;
  sp.effort_init = 0.9;
  const PlayerType t = PlayerType::default_type(sp);
  EXPECT_DOUBLE_EQ(t.player_decay, 0.5);
  EXPECT_DOUBLE_EQ(t.effort_max, 0.9);
  EXPECT_EQ(t.id, 0);
}

}  // namespace
}  // namespace unison
