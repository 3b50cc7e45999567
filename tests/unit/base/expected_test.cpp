#include "unison/base/expected.hpp"

#include <gtest/gtest.h>

namespace unison {
namespace {

Expected<int> parse_digit(char c) {
  if (c < '0' || c > '9') return unexpected(std::string("not a digit: ") + c, "input:1");
  return c - '0';
}

TEST(Expected, HoldsValueOrError) {
  auto ok = parse_digit('7');
  ASSERT_TRUE(ok);
  EXPECT_EQ(*ok, 7);
  auto bad = parse_digit('x');
  ASSERT_FALSE(bad);
  EXPECT_EQ(bad.error().to_string(), "input:1: not a digit: x");
  EXPECT_EQ(bad.value_or(-1), -1);
}

TEST(Expected, VoidSpecialization) {
  Expected<void> ok;
  EXPECT_TRUE(ok);
  Expected<void> bad = unexpected("broken");
  EXPECT_FALSE(bad);
  EXPECT_EQ(bad.error().message, "broken");
}

}  // namespace
}  // namespace unison
