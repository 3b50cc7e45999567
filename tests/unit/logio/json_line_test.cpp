// JsonLine, the decision log's writer: what it writes is JSON that nlohmann parses back to the same values.
#include "unison/logio/json_line.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <nlohmann/json.hpp>
#include <random>

namespace unison::logio {
namespace {

TEST(JsonLine, NestedValuesRoundTrip) {
  std::string out;
  JsonLine j(out);
  j.begin_object();
  j.field("t", 42).field("x", -1.25).field("tiny", 0.001).field("flag", true).field("name", "play_on");
  j.key("empty").begin_array().end_array();
  j.key("list").begin_array();
  for (int i = 0; i < 3; ++i) j.begin_object().field("i", i).field("none", std::optional<int>{}).end_object();
  j.end_array();
  j.key("obj").begin_object().field("inner", std::optional<double>{2.5}).end_object();
  j.field("last", std::numeric_limits<double>::infinity());
  j.end_object();
  const auto v = nlohmann::json::parse(out);
  EXPECT_EQ(v["t"], 42);
  EXPECT_DOUBLE_EQ(v["x"].get<double>(), -1.25);
  EXPECT_DOUBLE_EQ(v["tiny"].get<double>(), 0.001);
  EXPECT_EQ(v["flag"], true);
  EXPECT_EQ(v["name"], "play_on");
  EXPECT_TRUE(v["empty"].is_array() && v["empty"].empty());
  ASSERT_EQ(v["list"].size(), 3u);
  EXPECT_EQ(v["list"][2]["i"], 2);
  EXPECT_TRUE(v["list"][1]["none"].is_null());
  EXPECT_DOUBLE_EQ(v["obj"]["inner"].get<double>(), 2.5);
  EXPECT_TRUE(v["last"].is_null());  // no JSON form for infinity
  std::printf("%s\n", out.c_str());
}

TEST(JsonLine, MilliWritesWhatTheRoundedDoubleWrites) {
  // value(Milli{v}) is the integer-arithmetic form of value(round(v * 1000) / 1000): the same
  // text for every v, over many magnitudes, signs, exact thousandths and halfway cases.
  std::mt19937_64 gen(7);
  std::uniform_real_distribution<double> mantissa(-1.0, 1.0);
  int checked = 0, differ = 0;
  const auto check = [&](double v) {
    std::string fast, slow;
    JsonLine(fast).value(JsonLine::Milli{v});
    JsonLine(slow).value(std::round(v * 1000.0) / 1000.0);
    ++checked;
    if (fast != slow && ++differ <= 5) ADD_FAILURE() << v << ": " << fast << " vs " << slow;
  };
  for (double v : {0.0, -0.0, 0.0004, -0.0004, 0.0005, -0.0005, 1.0, -1.0, 12.3, 7515.32, 0.001, 1e9, -52.5})
    check(v);
  for (int i = 0; i < 200000; ++i) check(mantissa(gen) * std::pow(10.0, i % 10 - 3));
  for (int k = -100000; k <= 100000; ++k) check(k / 1000.0);
  std::printf("%d numbers, %d written differently\n", checked, differ);
  EXPECT_EQ(differ, 0);
}

TEST(JsonLine, StringsAreEscaped) {
  const std::string nasty = "(say \"a\\b\")\n\t\x01 end";
  std::string out;
  JsonLine(out).begin_object().field("commands", nasty).end_object();
  EXPECT_EQ(nlohmann::json::parse(out)["commands"], nasty);
  EXPECT_EQ(out.find('\n'), std::string::npos);  // one record per line
}

}  // namespace
}  // namespace unison::logio
