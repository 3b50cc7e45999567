// rcg reader/writer against real rcssserver game logs (fixtures): complete reads, exact counts,
// byte-exact rewrite, gzip round trip, and errors that name file:line.
#include "unison/logio/rcg.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>

#include "test_util.hpp"

using namespace unison;
using namespace unison::logio;
using namespace unison::logio::test;

namespace {

/// Keeps every record (for equality after a round trip).
struct Collector : RcgVisitor {
  int version = 0;
  std::vector<std::string> header;
  std::vector<protocol::PlaymodeRecord> playmodes;
  std::vector<protocol::TeamRecord> teams;
  std::vector<protocol::ShowRecord> shows;
  std::vector<protocol::MsgRecord> msgs;
  std::vector<std::string> others;
  std::vector<Error> bad;
  std::size_t cut = 0;
  void on_header(int v) override { version = v; }
  std::size_t header_parsed = 0;
  std::vector<std::string> header_errors;
  template <typename T>
  void header_record(std::string_view t, const Expected<T>& parsed) {
    header.emplace_back(t);
    if (parsed) {
      ++header_parsed;
    } else {
      header_errors.push_back(parsed.error().to_string());
    }
  }
  std::optional<ServerParams> server_params;
  std::vector<PlayerType> types;
  void on_server_param(std::string_view t, const Expected<protocol::ServerParamMsg>& p,
                       std::size_t) override {
    header_record(t, p);
    if (p) server_params = p->params;
  }
  void on_player_param(std::string_view t, const Expected<protocol::PlayerParamMsg>& p,
                       std::size_t) override {
    header_record(t, p);
  }
  void on_player_type(std::string_view t, const Expected<protocol::PlayerTypeMsg>& p, std::size_t) override {
    header_record(t, p);
    if (p) types.push_back(p->type);
  }
  void on_playmode(const protocol::PlaymodeRecord& r, std::size_t) override { playmodes.push_back(r); }
  void on_team(const protocol::TeamRecord& r, std::size_t) override { teams.push_back(r); }
  void on_show(const protocol::ShowRecord& r, std::size_t) override { shows.push_back(r); }
  void on_msg(const protocol::MsgRecord& r, std::size_t) override { msgs.push_back(r); }
  void on_other(std::string_view t, std::size_t) override { others.emplace_back(t); }
  void on_bad_line(const RcgBadLine& b) override {
    bad.push_back(b.error);
    cut += b.cut_before_record;
  }
  bool operator==(const Collector& o) const {
    return version == o.version && header == o.header && playmodes == o.playmodes && teams == o.teams &&
           shows == o.shows && msgs == o.msgs && others == o.others;
  }
};

/// Reads `path`, rewrites it with the same version (and `compression`), and checks that the copy
/// has the same decompressed bytes and the same records.
void rewrite_and_compare(const std::string& path, Compression compression, const Collector& original,
                         const RcgReadOptions& options = {}) {
  const std::string out = (temp_dir() / (std::filesystem::path(path).filename().string() + ".copy")).string();
  {
    auto w = RcgWriter::open(out, RcgWriterOptions{original.version, compression, 6});
    ASSERT_TRUE(w.has_value()) << w.error().to_string();
    RcgCopier copier(*w);
    auto again = read_rcg(path, copier, options);
    ASSERT_TRUE(again.has_value()) << again.error().to_string();
    ASSERT_FALSE(copier.error().has_value());
    ASSERT_TRUE(w->close().has_value());
  }
  const std::string written = read_bytes(out);
  ASSERT_GE(written.size(), 2u);
  EXPECT_EQ(written[0] == '\x1f' && written[1] == '\x8b', compression == Compression::Gzip);
  EXPECT_EQ(first_difference(read_text(out), read_text(path)), "") << "rewrite of " << path;
  Collector back;
  auto sum = read_rcg(out, back, options);
  ASSERT_TRUE(sum.has_value()) << sum.error().to_string();
  EXPECT_EQ(sum->compression, compression);
  EXPECT_EQ(back.bad.size(), original.bad.size());
  EXPECT_TRUE(back == original);
  std::filesystem::remove(out);
}

}  // namespace

TEST(Rcg, HeliosMatchReadsCompletely) {
  const std::string path = fixture(kHeliosRcg);
  Collector c;
  auto sum = read_rcg(path, c);
  ASSERT_TRUE(sum.has_value()) << sum.error().to_string();
  EXPECT_EQ(sum->version, 6);
  EXPECT_EQ(sum->compression, Compression::Gzip);
  EXPECT_EQ(sum->lines, 6743u);
  EXPECT_EQ(sum->server_params, 1u);
  EXPECT_EQ(sum->player_params, 1u);
  EXPECT_EQ(sum->player_types, 18u);
  EXPECT_EQ(sum->shows, 6619u);
  EXPECT_EQ(sum->playmodes, 96u);
  EXPECT_EQ(sum->teams, 6u);
  EXPECT_EQ(sum->msgs, 1u);
  EXPECT_EQ(sum->others, 0u);
  EXPECT_EQ(sum->last_time, 6000);
  ASSERT_TRUE(sum->last_team.has_value());
  EXPECT_EQ(sum->last_team->teams.left, "HELIOS_A");
  EXPECT_EQ(sum->last_team->teams.right, "HELIOS_B");
  EXPECT_EQ(sum->last_team->teams.score_l, 2);
  EXPECT_EQ(sum->last_team->teams.score_r, 2);
  EXPECT_EQ(c.msgs.back().text, "(result 202612130536 HELIOS_A_2-vs-HELIOS_B_2)");
  // Header records also come parsed by core/protocol.
  EXPECT_EQ(c.header_parsed, 20u) << (c.header_errors.empty() ? "" : c.header_errors.front());
  ASSERT_TRUE(c.server_params.has_value());
  EXPECT_TRUE(c.server_params->synch_mode);
  EXPECT_EQ(c.types.size(), 18u);
  std::printf("HELIOS rcg header: %zu of 20 records parsed by core/protocol\n", c.header_parsed);
  // The second half starts at (playmode 3001 kick_off_r).
  bool second_half = false;
  for (const auto& pm : c.playmodes) second_half |= pm.time == 3001 && pm.mode == PlayMode::KickOffRight;
  EXPECT_TRUE(second_half);
  std::size_t players = 0, kicks = 0;
  for (const auto& s : c.shows) {
    players += s.players.size();
    for (const auto& p : s.players) {
      EXPECT_TRUE(p.focus_point && p.capacity && p.counts.change_focus);  // v6 carries them all
      kicks += (p.state & protocol::player_state::kKick) != 0;
    }
  }
  EXPECT_EQ(players, 6619u * 22u);
  std::printf(
      "HELIOS rcg v6: %zu lines, %zu shows (%zu player entries, %zu with the kick bit), %zu playmodes, "
      "%zu team lines, %zu msg, final %s %d-%d %s\n",
      sum->lines, sum->shows, players, kicks, sum->playmodes, sum->teams, sum->msgs,
      sum->last_team->teams.left.c_str(), sum->last_team->teams.score_l, sum->last_team->teams.score_r,
      sum->last_team->teams.right.c_str());
  // Every show re-serializes to the server's bytes and the copy reads back to equal records.
  rewrite_and_compare(path, Compression::None, c);
  rewrite_and_compare(path, Compression::Gzip, c);
}

TEST(Rcg, CompetitionLogV5ReadsCompletely) {
  const std::string path = fixture(kCompetitionRcg);
  Collector c;
  auto sum = read_rcg(path, c);
  ASSERT_TRUE(sum.has_value()) << sum.error().to_string();
  EXPECT_EQ(sum->version, 5);
  EXPECT_EQ(sum->shows, 540u);
  EXPECT_EQ(sum->playmodes, 6u);
  EXPECT_EQ(sum->teams, 2u);
  EXPECT_EQ(sum->player_types, 18u);
  EXPECT_EQ(sum->last_time, 485);
  EXPECT_EQ(sum->last_team->teams.score_l, 0);
  EXPECT_EQ(sum->last_team->teams.score_r, 1);
  ASSERT_EQ(c.msgs.size(), 1u);
  EXPECT_EQ(c.msgs[0].time, 1855);
  std::size_t pointing = 0;
  for (const auto& s : c.shows)
    for (const auto& p : s.players) {
      EXPECT_FALSE(p.focus_point.has_value());  // an older server: no (fp ..), 11 counts
      EXPECT_FALSE(p.counts.change_focus.has_value());
      EXPECT_TRUE(p.capacity.has_value());
      pointing += p.point.has_value();
    }
  EXPECT_GT(pointing, 0u);
  // An older server (2019): the protocol parser may refuse its parameter sets; the raw text is kept.
  std::printf("competition header: %zu of 20 parsed by core/protocol%s%s\n", c.header_parsed,
              c.header_errors.empty() ? "" : "; first error: ",
              c.header_errors.empty() ? "" : c.header_errors.front().substr(0, 120).c_str());
  std::printf("competition rcg v5: %zu shows, %zu playmodes, %zu player entries pointing, final %d-%d\n",
              sum->shows, sum->playmodes, pointing, sum->last_team->teams.score_l,
              sum->last_team->teams.score_r);
  rewrite_and_compare(path, Compression::Gzip, c);
  // Also through a std::istream (gzip detected from the bytes).
  std::ifstream in(path, std::ios::binary);
  Collector c2;
  auto s2 = read_rcg(in, path, c2);
  ASSERT_TRUE(s2.has_value()) << s2.error().to_string();
  EXPECT_TRUE(c2 == c);
}

TEST(Rcg, GoldenLogsReadAndRewriteExactly) {
  std::size_t files = 0, shows = 0, playmodes = 0, msgs = 0, teams = 0, bad = 0, cut = 0;
  std::vector<std::string> bad_where;
  // Lenient: two of these runs ended with the server stopping mid-show (SIGINT at the end of the
  // run), leaving "(show ... (s 8000 1 1 (msg 43 1 \"(result ...)\")" on one line.
  const RcgReadOptions lenient{false};
  for (const auto& dir : {"physics", "referee", "sensors", "errors"}) {
    const auto logs = std::filesystem::path(fixture("rcssserver-19/golden")) / dir / "logs";
    if (!std::filesystem::exists(logs)) continue;
    for (const auto& e : std::filesystem::directory_iterator(logs)) {
      const std::string p = e.path().string();
      if (p.size() < 7 || p.substr(p.size() - 7) != ".rcg.gz") continue;
      Collector c;
      auto sum = read_rcg(p, c, lenient);
      ASSERT_TRUE(sum.has_value()) << sum.error().to_string();
      ++files;
      bad += sum->bad_lines;
      cut += c.cut;
      for (const auto& err : c.bad) bad_where.push_back(err.where.substr(err.where.find("golden/")));
      shows += sum->shows;
      playmodes += sum->playmodes;
      msgs += sum->msgs;
      teams += sum->teams;
      rewrite_and_compare(p, Compression::None, c, lenient);
    }
  }
  EXPECT_EQ(files, 99u);
  EXPECT_EQ(bad, 2u);
  EXPECT_EQ(cut, 2u);  // both are a cut show followed by the result msg, which is still read
  for (const auto& w : bad_where) std::printf("  cut show line: %s\n", w.c_str());
  EXPECT_EQ(shows, 11747u - 2u);  // 11747 "(show" lines, of which the 2 cut ones are not shows
  EXPECT_EQ(playmodes, 121u);
  std::printf(
      "golden rcg: %zu files, %zu shows, %zu playmodes, %zu team, %zu msg lines, %zu cut lines; all "
      "rewritten byte-exact\n",
      files, shows, playmodes, teams, msgs, bad);
}

TEST(Rcg, TruncatedAndCorruptGzipNameFileAndLine) {
  const std::string original = read_bytes(fixture(kCompetitionRcg));
  const auto dir = temp_dir();
  // Cut in the middle of the compressed stream.
  const std::string cut = (dir / "cut.rcg.gz").string();
  write_bytes(cut, original.substr(0, original.size() / 2));
  Collector c;
  auto r = read_rcg(cut, c);
  ASSERT_FALSE(r.has_value());
  EXPECT_EQ(r.error().where.rfind(cut + ":", 0), 0u) << r.error().to_string();
  EXPECT_NE(r.error().message.find("truncated"), std::string::npos) << r.error().to_string();
  EXPECT_GT(c.shows.size(), 100u);  // everything before the cut was delivered
  std::printf("cut gzip: %s (after %zu shows)\n", r.error().to_string().c_str(), c.shows.size());
  // Damaged bytes in the middle (deflate data or the CRC fails).
  std::string damaged = original;
  for (std::size_t i = damaged.size() / 3; i < damaged.size() / 3 + 64; ++i)
    damaged[i] = static_cast<char>(~damaged[i]);
  const std::string bad = (dir / "damaged.rcg.gz").string();
  write_bytes(bad, damaged);
  Collector c2;
  auto r2 = read_rcg(bad, c2);
  ASSERT_FALSE(r2.has_value());
  EXPECT_EQ(r2.error().where.rfind(bad + ":", 0), 0u) << r2.error().to_string();
  std::printf("damaged gzip: %s\n", r2.error().to_string().c_str());
  // A plain file cut in the middle of a show line.
  const std::string text = read_text(fixture(kCompetitionRcg));
  const std::string half = (dir / "half.rcg").string();
  write_bytes(half, text.substr(0, text.size() / 2));
  auto r3 = read_rcg(half, c);
  ASSERT_FALSE(r3.has_value());
  EXPECT_NE(r3.error().message.find("last line is cut"), std::string::npos) << r3.error().to_string();
  EXPECT_EQ(r3.error().where.rfind(half + ":", 0), 0u);
  std::printf("cut text: %s\n", r3.error().to_string().substr(0, 160).c_str());
  // Foreign files.
  Collector c4;
  auto r4 = read_rcg(fixture(kHeliosRcl), c4);
  ASSERT_FALSE(r4.has_value());
  EXPECT_EQ(r4.error().to_string(), fixture(kHeliosRcl) + ":1: not an rcg file (no ULG header)");
  write_bytes((dir / "bin.rcg").string(), std::string("ULG\x03\x00\x01", 6));
  auto r5 = read_rcg((dir / "bin.rcg").string(), c4);
  ASSERT_FALSE(r5.has_value());
  EXPECT_EQ(r5.error().message, "binary rcg version 3 is not supported");
  auto r6 = read_rcg((dir / "missing.rcg").string(), c4);
  ASSERT_FALSE(r6.has_value());
  EXPECT_NE(r6.error().message.find("cannot open"), std::string::npos);
}

TEST(Rcg, BadLinesStopOrAreSkipped) {
  const auto dir = temp_dir();
  const std::string path = (dir / "bad.rcg").string();
  write_bytes(
      path,
      "ULG5\n(playmode 1 kick_off_l)\n(show 1 ((b) 0 0 0 0) ((l 1) 0 0x9 -34 0 0 0 163.655 0 (v h 180) "
      "(s 8000 1 1 130600) (c 0 0 293 0 1 294 1 0 0 0 0)))\n(show 2 ((b) 0 0 x 0))\n"
      "(team_graphic_l (0 0 \"8 8 1 1\"))\n(team 2 A B 0 0)\n");
  Collector strict;
  auto r = read_rcg(path, strict);
  ASSERT_FALSE(r.has_value());
  EXPECT_EQ(r.error().where, path + ":4");
  EXPECT_NE(r.error().message.find("ball vx"), std::string::npos) << r.error().message;
  Collector lenient;
  auto s = read_rcg(path, lenient, RcgReadOptions{false});
  ASSERT_TRUE(s.has_value());
  EXPECT_EQ(s->bad_lines, 1u);
  EXPECT_EQ(s->shows, 1u);
  EXPECT_EQ(s->others, 1u);  // the team graphic line is passed on, not an error
  EXPECT_EQ(s->teams, 1u);
  ASSERT_EQ(lenient.bad.size(), 1u);
  EXPECT_EQ(lenient.cut, 0u);
  EXPECT_EQ(lenient.bad[0].where, path + ":4");
}

TEST(Rcg, CutShowFollowedByResultMsg) {
  const std::string path = fixture("rcssserver-19/golden/referee/logs/goal_r.rcg.gz");
  Collector strict;
  auto r = read_rcg(path, strict);
  ASSERT_FALSE(r.has_value());
  EXPECT_EQ(r.error().where, path + ":120");
  EXPECT_NE(r.error().message.find("cut off mid-line"), std::string::npos) << r.error().message;
  Collector lenient;
  auto s = read_rcg(path, lenient, RcgReadOptions{false});
  ASSERT_TRUE(s.has_value());
  ASSERT_EQ(lenient.msgs.size(), 1u);
  EXPECT_EQ(lenient.msgs[0].text, "(result 202612130623 GoldL_0-vs-GoldR_1)");
  std::printf("goal_r.rcg: %s\n", r.error().to_string().substr(0, 140).c_str());
}

TEST(Rcg, WriterClosesAndRefusesLaterWrites) {
  const std::string path = (temp_dir() / "w.rcg.gz").string();
  {
    auto w = RcgWriter::open(path, RcgWriterOptions{6, Compression::Gzip, 6});
    ASSERT_TRUE(w.has_value());
    ASSERT_TRUE(w->write_playmode({1, PlayMode::KickOffLeft}));
    ASSERT_TRUE(w->flush());
    ASSERT_TRUE(w->write_team({1, protocol::TeamScores{"A", "B", 0, 0, std::nullopt}}));
    // No explicit close: the destructor finishes the gzip stream.
  }
  EXPECT_EQ(read_text(path), "ULG6\n(playmode 1 kick_off_l)\n(team 1 A B 0 0)\n");
  auto w = RcgWriter::open(path, RcgWriterOptions{5, Compression::None, 6});
  ASSERT_TRUE(w.has_value());
  ASSERT_TRUE(w->close());
  EXPECT_FALSE(w->write_line("(x)").has_value());
  EXPECT_TRUE(w->close().has_value());  // twice is harmless
  EXPECT_FALSE(RcgWriter::open(path, RcgWriterOptions{3, Compression::None, 6}).has_value());
  EXPECT_FALSE(RcgWriter::open("/nonexistent-dir/x.rcg").has_value());
}
