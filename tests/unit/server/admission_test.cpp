// Datagram admission (unison/server/net/admission.hpp): the one check every server socket makes.
#include "unison/server/net/admission.hpp"

#include <gtest/gtest.h>

#include <string>

namespace unison::server {
namespace {

net::Datagram datagram(std::string data) {
  net::Datagram d;
  d.data = std::move(data);
  d.from = net::Endpoint{"127.0.0.1", 4000};
  return d;
}

TEST(Admission, TextUpToTheFirstNulIsAdmitted) {
  ServerStats stats;
  const net::Datagram d = datagram(std::string("(dash 100)\0junk", 16));
  const auto a = admit_datagram(d, 8192, stats);
  ASSERT_TRUE(a);
  EXPECT_EQ(a->text, "(dash 100)");
  EXPECT_TRUE(a->nul_terminated);
  EXPECT_EQ(stats.dropped_oversized, 0u);
  EXPECT_EQ(stats.dropped_binary, 0u);
}

TEST(Admission, MissingNulIsReported) {
  ServerStats stats;
  const net::Datagram d = datagram("(turn 30)\n");
  const auto a = admit_datagram(d, 8192, stats);
  ASSERT_TRUE(a);
  EXPECT_EQ(a->text, "(turn 30)\n");  // tab, newline and carriage return are text
  EXPECT_FALSE(a->nul_terminated);
}

TEST(Admission, OversizedIsDroppedAndCountedEvenWhenItIsText) {
  ServerStats stats;
  EXPECT_TRUE(admit_datagram(datagram(std::string(16, 'a')), 16, stats));  // at the limit: kept
  EXPECT_FALSE(admit_datagram(datagram(std::string(17, 'a')), 16, stats));
  EXPECT_EQ(stats.dropped_oversized, 1u);
  EXPECT_EQ(stats.dropped_binary, 0u);
}

TEST(Admission, BinaryBeforeTheNulIsDroppedAndCounted) {
  ServerStats stats;
  EXPECT_FALSE(admit_datagram(datagram("(say \x01)"), 8192, stats));
  EXPECT_FALSE(admit_datagram(datagram("(say \xc3\xa9)"), 8192, stats));  // non-ASCII
  EXPECT_FALSE(admit_datagram(datagram("(say \x7f)"), 8192, stats));      // DEL
  EXPECT_EQ(stats.dropped_binary, 3u);
  // Bytes after the NUL are never read.
  EXPECT_TRUE(admit_datagram(datagram(std::string("(done)\0\x01\xff", 9)), 8192, stats));
  EXPECT_EQ(stats.dropped_binary, 3u);
  EXPECT_EQ(stats.dropped_oversized, 0u);
}

TEST(Admission, EmptyAndNulFirstAreAdmittedAsEmptyText) {
  ServerStats stats;
  auto a = admit_datagram(datagram(std::string("\0(dash 1)", 9)), 8192, stats);
  ASSERT_TRUE(a);
  EXPECT_TRUE(a->text.empty());
  EXPECT_TRUE(a->nul_terminated);
  a = admit_datagram(datagram(""), 8192, stats);
  ASSERT_TRUE(a);
  EXPECT_TRUE(a->text.empty());
}

TEST(Admission, IsBinaryMatchesRcssserversTextSet) {
  for (int b = 0; b < 256; ++b) {
    const char c = static_cast<char>(b);
    const bool text = (b >= 0x20 && b < 0x7f) || c == '\t' || c == '\n' || c == '\r';
    EXPECT_EQ(is_binary(std::string(1, c)), !text) << "byte " << b;
  }
}

}  // namespace
}  // namespace unison::server
