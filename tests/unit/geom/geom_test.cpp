#include <gtest/gtest.h>

#include "unison/geom/shapes.hpp"

namespace unison {
namespace {

TEST(Angle, NormalizesToHalfOpenRange) {
  EXPECT_DOUBLE_EQ(Angle::deg(180).deg(), 180.0);
  EXPECT_DOUBLE_EQ(Angle::deg(-180).deg(), 180.0);
  EXPECT_NEAR(Angle::deg(270).deg(), -90.0, 1e-12);
  EXPECT_NEAR(Angle::deg(-725).deg(), -5.0, 1e-9);
  EXPECT_NEAR((Angle::deg(170) + Angle::deg(20)).deg(), -170.0, 1e-12);
}

TEST(Vec2, PolarAndRotation) {
  const Vec2 v = Vec2::polar(2.0, Angle::deg(90));
  EXPECT_NEAR(v.x, 0.0, 1e-12);
  EXPECT_NEAR(v.y, 2.0, 1e-12);
  EXPECT_NEAR(v.dir().deg(), 90.0, 1e-12);
  const Vec2 r = Vec2{1, 0}.rotated(Angle::deg(-90));
  EXPECT_NEAR(r.y, -1.0, 1e-12);
  EXPECT_DOUBLE_EQ(Vec2{}.dir().deg(), 0.0);
}

TEST(Shapes, SegmentIntersectionAndRect) {
  const Segment a{{0, 0}, {2, 2}}, b{{0, 2}, {2, 0}};
  auto p = a.intersection(b);
  ASSERT_TRUE(p);
  EXPECT_NEAR(p->x, 1.0, 1e-12);
  EXPECT_FALSE(a.intersection(Segment{{3, 0}, {3, 5}}));
  const Rect field = Rect::from_center({0, 0}, 105, 68);
  EXPECT_TRUE(field.contains({52.5, -34}));
  EXPECT_FALSE(field.contains({52.6, 0}));
  EXPECT_DOUBLE_EQ(field.clamp({60, 0}).x, 52.5);
}

}  // namespace
}  // namespace unison
