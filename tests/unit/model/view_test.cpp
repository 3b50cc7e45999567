#include "unison/model/view.hpp"

#include <gtest/gtest.h>

#include "unison/model/params.hpp"

namespace unison {
namespace {

// rcssserver's Player::change_view with the default server::visible_angle (90): the exact cone
// widths the server's see and show and the world model use.
TEST(ViewCone, RcssserverWidthsAtTheDefaultVisibleAngle) {
  const double va = ServerParams{}.visible_angle;
  EXPECT_EQ(view_cone_deg(ViewWidth::Narrow, true, va), 60.0);
  EXPECT_EQ(view_cone_deg(ViewWidth::Normal, true, va), 120.0);
  EXPECT_EQ(view_cone_deg(ViewWidth::Wide, true, va), 180.0);
  EXPECT_EQ(view_cone_deg(ViewWidth::Narrow, false, va), 45.0);
  EXPECT_EQ(view_cone_deg(ViewWidth::Normal, false, va), 90.0);
  EXPECT_EQ(view_cone_deg(ViewWidth::Wide, false, va), 180.0);
}

TEST(ViewCone, SynchSeeFromProtocol18OrWhenAsked) {
  EXPECT_TRUE(synch_see_mode(18, false));
  EXPECT_TRUE(synch_see_mode(19, false));
  EXPECT_TRUE(synch_see_mode(17, true));
  EXPECT_FALSE(synch_see_mode(17, false));
}

TEST(ViewCone, ScalesWithVisibleAngle) {
  EXPECT_DOUBLE_EQ(view_cone_deg(ViewWidth::Narrow, true, 60.0), 40.0);
  EXPECT_DOUBLE_EQ(view_cone_deg(ViewWidth::Normal, false, 60.0), 60.0);
  EXPECT_DOUBLE_EQ(view_cone_deg(ViewWidth::Wide, true, 60.0), 120.0);
}

}  // namespace
}  // namespace unison
