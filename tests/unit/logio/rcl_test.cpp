// rcl text logs of the real server: complete reads, counts by kind, byte-exact rewrite.
#include "unison/logio/rcl.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>

#include "test_util.hpp"

using namespace unison;
using namespace unison::logio;
using namespace unison::logio::test;

namespace {

struct Keep : RclVisitor {
  std::vector<RclRecord> records;
  void on_record(const RclRecord& r, std::size_t) override { records.push_back(r); }
};

/// Writes the records back and compares the bytes with the original's.
void rewrite_and_compare(const std::string& path, const std::vector<RclRecord>& records, Compression c,
                         bool last_line_cut = false) {
  const std::string out = (temp_dir() / (std::filesystem::path(path).filename().string() + ".copy")).string();
  {
    auto w = RclWriter::open(out, c);
    ASSERT_TRUE(w.has_value()) << w.error().to_string();
    for (const auto& r : records) ASSERT_TRUE(w->write(r));
  }
  // The writer ends every record with a newline, also the one the server never finished.
  EXPECT_EQ(first_difference(read_text(out), read_text(path) + (last_line_cut ? "\n" : "")), "") << path;
  Keep again;
  auto sum = read_rcl(out, again);
  ASSERT_TRUE(sum.has_value());
  EXPECT_EQ(sum->compression, c);
  EXPECT_TRUE(again.records == records);
  std::filesystem::remove(out);
}

}  // namespace

TEST(Rcl, HeliosMatchReadsCompletely) {
  const std::string path = fixture(kHeliosRcl);
  Keep k;
  auto sum = read_rcl(path, k);
  ASSERT_TRUE(sum.has_value()) << sum.error().to_string();
  EXPECT_EQ(sum->lines, 164129u);
  EXPECT_EQ(sum->records, 164129u);
  EXPECT_EQ(sum->continuation_lines, 0u);
  EXPECT_EQ(sum->recv, 164019u);
  EXPECT_EQ(sum->referee, 110u);
  EXPECT_EQ(sum->send + sum->other, 0u);
  EXPECT_EQ(sum->from_players + sum->from_online_coaches + sum->from_trainer, sum->recv);
  EXPECT_EQ(sum->from_trainer, 0u);
  const RclRecord& first = k.records.front();
  EXPECT_EQ(first.time, 0);
  EXPECT_EQ(first.stime, 26);
  EXPECT_EQ(first.kind, RclKind::Recv);
  EXPECT_EQ(first.sender, RclSender::Player);
  EXPECT_EQ(first.team, "HELIOS_A");
  EXPECT_EQ(first.unum, 1);
  EXPECT_EQ(first.message, "(init HELIOS_A (version 18) (goalie))");
  std::size_t goals = 0;
  for (const auto& r : k.records)
    goals += r.kind == RclKind::Referee && r.message.rfind("goal_", 0) == 0 &&
             r.message.rfind("goal_kick", 0) != 0;
  EXPECT_EQ(goals, 4u);  // 2-2
  std::printf(
      "HELIOS rcl: %zu lines, %zu records: %zu recv (%zu players, %zu online coaches), %zu referee "
      "(%zu goals), last time %d\n",
      sum->lines, sum->records, sum->recv, sum->from_players, sum->from_online_coaches, sum->referee, goals,
      sum->last_time);
  rewrite_and_compare(path, k.records, Compression::Gzip);
}

TEST(Rcl, GoldenLogsWithMultiLineMessages) {
  std::size_t files = 0, records = 0, continuation = 0, trainer = 0, coaches = 0, referee = 0, cut = 0;
  for (const auto& dir : {"physics", "referee", "sensors", "errors"}) {
    const auto logs = std::filesystem::path(fixture("rcssserver-19/golden")) / dir / "logs";
    if (!std::filesystem::exists(logs)) continue;
    for (const auto& e : std::filesystem::directory_iterator(logs)) {
      const std::string p = e.path().string();
      if (p.size() < 7 || p.substr(p.size() - 7) != ".rcl.gz") continue;
      Keep k;
      auto sum = read_rcl(p, k);
      ASSERT_TRUE(sum.has_value()) << sum.error().to_string();
      ++files;
      records += sum->records;
      continuation += sum->continuation_lines;
      trainer += sum->from_trainer;
      coaches += sum->from_online_coaches;
      referee += sum->referee;
      EXPECT_EQ(sum->lines, sum->records + sum->continuation_lines);
      cut += sum->last_line_cut;
      rewrite_and_compare(p, k.records, Compression::None, sum->last_line_cut);
    }
  }
  EXPECT_EQ(files, 99u);
  EXPECT_EQ(continuation, 3u);  // "(turn_neck\n5)\n" sent by the errors run
  EXPECT_EQ(trainer, 13020u);
  EXPECT_EQ(cut, 3u);  // E3a, E3b, E3h: the server crashed on an oversized datagram mid-line
  std::printf(
      "golden rcl: %zu files, %zu records, %zu continuation lines, %zu trainer, %zu online coach, "
      "%zu referee, %zu files with a cut last line; all rewritten byte-exact\n",
      files, records, continuation, trainer, coaches, referee, cut);
}

TEST(Rcl, ParseForms) {
  auto r = parse_rcl("12,0\tRecv A.b/c:<=>?@[]^_1: (dash 100)");
  ASSERT_TRUE(r.has_value());
  EXPECT_EQ(r->team, "A.b/c:<=>?@[]^");
  EXPECT_EQ(r->unum, 1);
  EXPECT_EQ(r->message, "(dash 100)");
  auto t = parse_rcl("3,1\tRecv Coach: (look)");
  ASSERT_TRUE(t.has_value());
  EXPECT_EQ(t->sender, RclSender::Trainer);
  auto ref = parse_rcl("254,0\t(referee goal_l_1)");
  ASSERT_TRUE(ref.has_value());
  EXPECT_EQ(ref->kind, RclKind::Referee);
  EXPECT_EQ(ref->message, "goal_l_1");
  EXPECT_EQ(serialize_rcl(*ref), "254,0\t(referee goal_l_1)");
  auto other = parse_rcl("5,0\tsomething else");
  ASSERT_TRUE(other.has_value());
  EXPECT_EQ(other->kind, RclKind::Other);
  EXPECT_EQ(serialize_rcl(*other), "5,0\tsomething else");
  EXPECT_FALSE(parse_rcl("x,0\tRecv").has_value());
}

TEST(Rcl, ErrorsNameFileAndLine) {
  const std::string original = read_bytes(fixture(kHeliosRcl));
  const std::string cut = (temp_dir() / "cut.rcl.gz").string();
  write_bytes(cut, original.substr(0, original.size() / 3));
  Keep k;
  auto r = read_rcl(cut, k);
  ASSERT_FALSE(r.has_value());
  EXPECT_EQ(r.error().where.rfind(cut + ":", 0), 0u);
  EXPECT_NE(r.error().message.find("truncated"), std::string::npos);
  std::printf("cut rcl: %s after %zu records\n", r.error().to_string().c_str(), k.records.size());
  Keep k2;
  auto f = read_rcl(fixture(kCompetitionRcg), k2);
  ASSERT_FALSE(f.has_value());
  EXPECT_EQ(f.error().where, fixture(kCompetitionRcg) + ":1");
}
