// Monitor messages against what rcssserver 19 sent to a real monitor (fixtures/rcssserver-19/
// monitor): every show parses and re-serializes to the same bytes.
#include "unison/protocol/monitor.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <random>

#include "test_util.hpp"

using namespace unison;
using namespace unison::protocol;
using unison::logio::test::fixture;

namespace {

struct MonitorCapture {
  std::vector<std::string> client;  ///< "C>" datagrams
  std::vector<std::string> shows;   ///< "S>" datagrams that are shows
  std::size_t server_datagrams = 0;
};

/// Lines "S> [t=0.004308 from=59814] (show ...)"; the datagram follows "] ".
MonitorCapture load(const std::string& rel) {
  MonitorCapture cap;
  auto in = logio::LineReader::open(logio::test::fixture(rel));
  if (!in) return cap;
  while (auto next = in->next()) {
    const std::string line(*next);
    const bool server = line.rfind("S> ", 0) == 0;
    const bool client = line.rfind("C> ", 0) == 0;
    if (!server && !client) continue;
    const auto close = line.find("] ");
    if (close == std::string::npos) continue;
    const std::string datagram = line.substr(close + 2);
    if (client) cap.client.push_back(datagram);
    if (server) ++cap.server_datagrams;
    if (server && datagram.rfind("(show ", 0) == 0) cap.shows.push_back(datagram);
  }
  return cap;
}

void check_capture(const std::string& rel, int version, std::size_t expected_shows) {
  const MonitorCapture cap = load(rel);
  ASSERT_FALSE(cap.client.empty());
  auto v = parse_dispinit(cap.client.front());
  ASSERT_TRUE(v.has_value()) << v.error().to_string();
  EXPECT_EQ(*v, version);
  EXPECT_EQ(serialize_dispinit(version), cap.client.front());
  ASSERT_EQ(cap.shows.size(), expected_shows);
  std::size_t players = 0, exact = 0, focus_points = 0, capacities = 0, change_focus = 0, attention = 0;
  for (const std::string& text : cap.shows) {
    auto show = parse_show(text);
    ASSERT_TRUE(show.has_value()) << show.error().to_string();
    ASSERT_TRUE(show->playmode.has_value());
    ASSERT_TRUE(show->teams.has_value());
    EXPECT_EQ(show->players.size(), 22u);
    players += show->players.size();
    for (const auto& p : show->players) {
      focus_points += p.focus_point.has_value();
      capacities += p.capacity.has_value();
      change_focus += p.counts.change_focus.has_value();
      attention += p.focus.has_value();
    }
    // Byte for byte as the server wrote it, both as "what it holds" and as "what version N carries".
    EXPECT_EQ(serialize_show(*show), text);
    EXPECT_EQ(serialize_show(*show, ShowFormat{version, true}), text);
    exact += serialize_show(*show) == text;
    // And the record survives its own text.
    auto again = parse_show(serialize_show(*show));
    ASSERT_TRUE(again.has_value());
    EXPECT_EQ(*again, *show);
  }
  // monitor v4: capacity, no focus point, 11 counts; v5 adds (fp ..) and change_focus.
  EXPECT_EQ(capacities, players);
  EXPECT_EQ(focus_points, version >= 5 ? players : 0u);
  EXPECT_EQ(change_focus, version >= 5 ? players : 0u);
  std::printf(
      "%s: dispinit v%d, %zu server datagrams, %zu shows (%zu players, %zu with (f ..)) parsed, "
      "%zu re-serialized byte-exact\n",
      rel.c_str(), version, cap.server_datagrams, cap.shows.size(), players, attention, exact);
}

}  // namespace

TEST(Monitor, V5ShowsRoundTripByteExact) { check_capture("rcssserver-19/monitor/monitor-v5.txt.gz", 5, 40); }
TEST(Monitor, V4ShowsRoundTripByteExact) { check_capture("rcssserver-19/monitor/monitor-v4.txt.gz", 4, 10); }

TEST(Monitor, ShowFieldsOfARealShow) {
  const auto cap = load("rcssserver-19/monitor/monitor-v5.txt.gz");
  auto show = parse_show(cap.shows.front());
  ASSERT_TRUE(show.has_value());
  // (show 189 (pm 24) (tm HELIOS_A HELIOS_B 1 0) ((b) -3.555 0.7438 0 0) ((l 1) 0 0x9 -49.4715 -0.021
  //  -0 0 90.551 -90 (v h 180) (fp 0 0) (s 8000 1 1 130555) (f l 2) (c 0 1 385 0 1 387 1 6 0 0 199 0)) ...
  EXPECT_EQ(show->time, 189);
  EXPECT_EQ(*show->playmode, PlayMode::FoulChargeLeft);  // index 24
  EXPECT_EQ(show->teams->left, "HELIOS_A");
  EXPECT_EQ(show->teams->score_l, 1);
  EXPECT_DOUBLE_EQ(show->ball.x, -3.555);
  const ShowPlayer& g = show->players[0];
  EXPECT_EQ(g.id, (PlayerId{Side::Left, 1}));
  EXPECT_EQ(g.state, player_state::kStand | player_state::kGoalie);
  EXPECT_DOUBLE_EQ(g.x, -49.4715);
  EXPECT_TRUE(std::signbit(g.vx));  // "-0" is kept
  EXPECT_DOUBLE_EQ(g.body, 90.551);
  EXPECT_DOUBLE_EQ(g.neck, -90);
  EXPECT_TRUE(g.high_quality);
  EXPECT_DOUBLE_EQ(g.view_width, 180);
  EXPECT_EQ(*g.capacity, 130555);
  EXPECT_EQ(*g.focus, (PlayerId{Side::Left, 2}));
  EXPECT_EQ(g.counts.turn, 385);
  EXPECT_EQ(g.counts.attentionto, 199);
  EXPECT_EQ(*g.counts.change_focus, 0);
  EXPECT_EQ(show->players[21].id, (PlayerId{Side::Right, 11}));
}

TEST(Monitor, VersionConversionAndDefaults) {
  const auto cap = load("rcssserver-19/monitor/monitor-v5.txt.gz");
  auto show = parse_show(cap.shows.front());
  ASSERT_TRUE(show.has_value());
  // As monitor v3 (= rcg 4): no fp, no capacity, 11 counts.
  const std::string v3 = serialize_show(*show, ShowFormat{3, true});
  EXPECT_EQ(v3.find("(fp "), std::string::npos);
  auto back = parse_show(v3);
  ASSERT_TRUE(back.has_value());
  EXPECT_FALSE(back->players[0].capacity.has_value());
  EXPECT_FALSE(back->players[0].counts.change_focus.has_value());
  // As a game-log line: no (pm)/(tm).
  const std::string log = serialize_show(*show, ShowFormat{5, false});
  EXPECT_EQ(log.find("(pm "), std::string::npos);
  EXPECT_EQ(log.find("(tm "), std::string::npos);
  // state 0 prints as "0" (std::showbase shows no 0x for zero), arm target after neck.
  ShowRecord s;
  s.time = 7;
  ShowPlayer p;
  p.id = {Side::Right, 3};
  p.point = ShowPoint{1.5, -2};
  p.capacity = 130600;
  s.players.push_back(p);
  EXPECT_EQ(serialize_show(s),
            "(show 7 ((b) 0 0 0 0) ((r 3) 0 0 0 0 0 0 0 0 1.5 -2 (v h 90) (s 0 0 0 130600) (c 0 0 0 0 0 0 0 "
            "0 0 0 0)))");
  auto parsed = parse_show(serialize_show(s));
  ASSERT_TRUE(parsed.has_value()) << parsed.error().to_string();
  EXPECT_EQ(*parsed, s);
}

TEST(Monitor, OtherRecords) {
  auto pm = parse_playmode("(playmode 3001 kick_off_r)");
  ASSERT_TRUE(pm.has_value());
  EXPECT_EQ(pm->time, 3001);
  EXPECT_EQ(pm->mode, PlayMode::KickOffRight);
  EXPECT_EQ(serialize_playmode(*pm), "(playmode 3001 kick_off_r)");
  EXPECT_FALSE(parse_playmode("(playmode 3 no_such_mode)").has_value());

  auto team = parse_team("(team 6000 HELIOS_A HELIOS_B 2 2)");
  ASSERT_TRUE(team.has_value());
  EXPECT_EQ(team->teams.score_r, 2);
  EXPECT_FALSE(team->teams.penalties.has_value());
  EXPECT_EQ(serialize_team(*team), "(team 6000 HELIOS_A HELIOS_B 2 2)");
  auto pen = parse_team("(team 6500 A null 3 3 4 1 3 2)");
  ASSERT_TRUE(pen.has_value());
  ASSERT_TRUE(pen->teams.penalties.has_value());
  EXPECT_EQ(pen->teams.penalties->miss_r, 2);
  EXPECT_EQ(serialize_team(*pen), "(team 6500 A null 3 3 4 1 3 2)");
  EXPECT_FALSE(parse_team("(team 1 A B 0)").has_value());

  auto msg = parse_msg("(msg 6000 1 \"(result 202612130536 HELIOS_A_2-vs-HELIOS_B_2)\")");
  ASSERT_TRUE(msg.has_value());
  EXPECT_EQ(msg->board, 1);
  EXPECT_EQ(msg->text, "(result 202612130536 HELIOS_A_2-vs-HELIOS_B_2)");
  // Quotes inside the text (a recorded say) are kept raw.
  const std::string say = "(msg 12 2 \"Recv T_1: (say \"hi there\")\")";
  auto m2 = parse_msg(say);
  ASSERT_TRUE(m2.has_value());
  EXPECT_EQ(m2->text, "Recv T_1: (say \"hi there\")");
  EXPECT_EQ(serialize_msg(*m2), say);
  EXPECT_FALSE(parse_msg("(msg 1 1 no quotes)").has_value());

  EXPECT_EQ(*parse_dispinit("(dispinit)"), 1);
  EXPECT_EQ(serialize_dispinit(1), "(dispinit)");
  EXPECT_FALSE(parse_dispinit("(dispinit version x)").has_value());
  EXPECT_FALSE(parse_dispinit("(init x)").has_value());
}

TEST(Monitor, ErrorsNameTheProblemAndNeverCrash) {
  const auto cap = load("rcssserver-19/monitor/monitor-v5.txt.gz");
  const std::string& text = cap.shows.front();
  auto cut = parse_show(text.substr(0, 200));
  ASSERT_FALSE(cut.has_value());
  EXPECT_NE(cut.error().message.find("show: expected"), std::string::npos) << cut.error().message;
  EXPECT_NE(cut.error().message.find("at offset"), std::string::npos);
  auto bad_state = parse_show(
      "(show 1 ((b) 0 0 0 0) ((l 1) 0 0xZZ 0 0 0 0 0 0 (v h 90) (s 1 1 1) (c 0 0 0 0 0 0 0 0 0 0 0)))");
  ASSERT_FALSE(bad_state.has_value());
  EXPECT_NE(bad_state.error().message.find("0xZZ"), std::string::npos);
  // Every prefix, and seeded random byte damage, of a real show: an error or a show, never a crash.
  std::size_t errors = 0, parsed = 0;
  for (std::size_t n = 0; n < text.size(); n += 7) (parse_show(text.substr(0, n)) ? parsed : errors)++;
  std::mt19937 rng(20261213);
  for (int i = 0; i < 2000; ++i) {
    std::string damaged = text;
    for (int k = 0; k < 3; ++k) damaged[rng() % damaged.size()] = static_cast<char>(rng() % 256);
    (parse_show(damaged) ? parsed : errors)++;
  }
  // Oversized and binary input.
  std::string huge = "(show 1 ((b) 0 0 0 0)";
  while (huge.size() < 100000) huge += text.substr(text.find(" ((l 1)"), 150);
  (void)parse_show(huge);
  (void)parse_show(std::string(9000, '\0'));
  (void)parse_show(std::string(20000, '('));
  std::printf("damaged shows: %zu rejected, %zu still parsed, none crashed\n", errors, parsed);
  EXPECT_GT(errors, 0u);
}
