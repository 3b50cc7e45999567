// LineReader / TextWriter: gzip detected from the bytes, round trips, concatenated members.
#include "unison/logio/text_file.hpp"

#include <gtest/gtest.h>

#include <zlib.h>

#include <sstream>

#include "test_util.hpp"

using namespace unison::logio;
using namespace unison::logio::test;

namespace {

std::vector<std::string> all_lines(LineReader& r) {
  std::vector<std::string> out;
  while (auto l = r.next()) out.emplace_back(*l);
  return out;
}

}  // namespace

TEST(TextFile, GzipRoundTripDetectedByMagicNotName) {
  const auto dir = temp_dir();
  const std::string gz_named_txt = (dir / "really_gzip.txt").string();
  const std::string plain_named_gz = (dir / "really_plain.gz").string();
  std::string big;
  for (int i = 0; i < 100000; ++i) big += "line " + std::to_string(i) + " \x01\x02 binary\r\n";
  for (auto [path, c] :
       {std::pair{gz_named_txt, Compression::Gzip}, std::pair{plain_named_gz, Compression::None}}) {
    {
      auto w = TextWriter::open(path, c, 9);
      ASSERT_TRUE(w.has_value());
      ASSERT_TRUE(w->write(big));
      ASSERT_TRUE(w->write("last line without newline"));
    }
    auto r = LineReader::open(path);
    ASSERT_TRUE(r.has_value());
    EXPECT_EQ(r->compression(), c);
    auto lines = all_lines(*r);
    ASSERT_EQ(lines.size(), 100001u);
    EXPECT_EQ(lines[99999], "line 99999 \x01\x02 binary\r");  // bytes are kept, '\r' too
    EXPECT_EQ(lines.back(), "last line without newline");
    EXPECT_FALSE(r->last_line_terminated());
    EXPECT_FALSE(r->error().has_value());
    EXPECT_EQ(r->line_number(), 100001u);
  }
}

TEST(TextFile, StreamsPlainGzipAndConcatenatedMembers) {
  // Two gzip members back to back (what `cat a.gz b.gz` gives); both must be read.
  auto gz = [](const std::string& s) {
    std::string out(compressBound(s.size()) + 64, '\0');
    z_stream zs{};
    deflateInit2(&zs, 6, Z_DEFLATED, 16 + MAX_WBITS, 8, Z_DEFAULT_STRATEGY);
    zs.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(s.data()));
    zs.avail_in = static_cast<uInt>(s.size());
    zs.next_out = reinterpret_cast<Bytef*>(out.data());
    zs.avail_out = static_cast<uInt>(out.size());
    deflate(&zs, Z_FINISH);
    out.resize(zs.total_out);
    deflateEnd(&zs);
    return out;
  };
  std::istringstream in(gz("a\nb\n") + gz("c\n"));
  auto r = LineReader::from_stream(in, "mem");
  EXPECT_EQ(r.compression(), Compression::Gzip);
  EXPECT_EQ(all_lines(r), (std::vector<std::string>{"a", "b", "c"}));
  EXPECT_FALSE(r.error().has_value());
  // Cut stream: an error naming the stream and line.
  const std::string whole = gz(std::string(100000, 'x') + "\n");
  std::istringstream cut(whole.substr(0, whole.size() - 10));
  auto rc = LineReader::from_stream(cut, "cutstream");
  EXPECT_TRUE(all_lines(rc).empty());
  ASSERT_TRUE(rc.error().has_value());
  EXPECT_EQ(rc.error()->to_string(), "cutstream:1: truncated gzip data (unexpected end of file)");
  std::istringstream plain("x\ny");
  auto rp = LineReader::from_stream(plain, "plain");
  EXPECT_EQ(rp.compression(), Compression::None);
  EXPECT_EQ(all_lines(rp), (std::vector<std::string>{"x", "y"}));
  std::istringstream empty("");
  auto re = LineReader::from_stream(empty, "empty");
  EXPECT_FALSE(re.next().has_value());
}

TEST(TextFile, OpenErrors) {
  auto r = LineReader::open("/nonexistent/file.rcg");
  ASSERT_FALSE(r.has_value());
  EXPECT_EQ(r.error().message, "cannot open '/nonexistent/file.rcg': No such file or directory");
  auto w = TextWriter::open("/nonexistent/file.rcg");
  ASSERT_FALSE(w.has_value());
  EXPECT_NE(w.error().message.find("for writing"), std::string::npos);
}
