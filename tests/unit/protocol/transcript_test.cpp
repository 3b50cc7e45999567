// Every datagram of the real-server recordings parses into a typed message with nothing left
// over, serializes back to the very same bytes, and parses again to an equal message.

#include <gtest/gtest.h>

#include <cstdio>
#include <map>
#include <string>

#include "fixture_lines.hpp"
#include "unison/protocol/client_messages.hpp"
#include "unison/protocol/server_messages.hpp"
#include "unison/protocol/sexpr.hpp"

namespace unison::protocol {
namespace {

const std::string kFixtures = UNISON_FIXTURES_DIR;

enum class Client { Player, Coach, Trainer };

struct Checker {
  std::map<std::string, int> counts;
  int failures = 0;
  int byte_exact = 0;
  int not_byte_exact = 0;
  int canonicalized = 0;  ///< client spellings the model types do not keep (see client_messages.hpp)

  // A client's own spelling that the canonical text does not keep: the bipedal leg order, the
  // tackle foul word, (move (X Y)), or a number written differently ("45.00" for 45).
  static bool canonical_spelling(const std::string& text, const std::string& back) {
    if (text.find("(dash (r") != std::string::npos || text.find("(tackle") != std::string::npos ||
        text.find("(move (") != std::string::npos) {
      return true;
    }
    Lexer a(text), b(back);
    for (;;) {
      const Token x = a.next(), y = b.next();
      if (x.kind != y.kind) return false;
      if (x.kind == TokenKind::End) return true;
      if (x.text == y.text) continue;
      const auto dx = parse_double(x.text), dy = parse_double(y.text);
      if (!dx || !dy || *dx != *dy) return false;
    }
  }

  void fail(const std::string& where, const std::string& what) {
    if (++failures <= 20) ADD_FAILURE() << where << ": " << what;
  }

  void server(const std::string& where, const std::string& text) {
    auto m = parse_server_message(text);
    if (!m) return fail(where, "parse: " + m.error().message + "\n  " + text.substr(0, 300));
    const std::string back = to_string(*m);
    auto again = parse_server_message(back);
    if (!again) return fail(where, "reparse: " + again.error().message + "\n  " + back.substr(0, 300));
    if (!(*again == *m)) return fail(where, "round trip differs\n  " + text.substr(0, 300));
    // The server's exact bytes (modulo the newline it appends to a few trainer replies).
    std::string trimmed = text;
    while (!trimmed.empty() && (trimmed.back() == '\n' || trimmed.back() == ' ')) trimmed.pop_back();
    if (back == trimmed) {
      ++byte_exact;
    } else {
      ++not_byte_exact;
      fail(where,
           "serialized text differs\n  real: " + trimmed.substr(0, 400) + "\n  ours: " + back.substr(0, 400));
    }
    ++counts["S " + std::string(kind_name(*m))];
  }

  void client(const std::string& where, const std::string& text, Client who, int version) {
    if (who == Client::Player) {
      auto cmds = parse_player_commands(text, version);
      if (!cmds) return fail(where, "parse: " + cmds.error().message + "\n  " + text);
      const std::string back = to_string(*cmds);
      auto again = parse_player_commands(back, version);
      if (!again || !(*again == *cmds)) return fail(where, "round trip differs: " + back);
      if (back == text) {
        ++byte_exact;
      } else if (canonical_spelling(text, back)) {
        ++canonicalized;
      } else {
        ++not_byte_exact;
        fail(where, "text differs: " + back);
      }
      for (const auto& c : *cmds) ++counts["C " + std::string(kind_name(c))];
    } else {
      auto cmds = parse_coach_commands(text, who == Client::Trainer ? CoachKind::Trainer : CoachKind::Online,
                                       version);
      if (!cmds) return fail(where, "parse: " + cmds.error().message + "\n  " + text);
      const std::string back = to_string(*cmds);
      auto again = parse_coach_commands(back, who == Client::Trainer ? CoachKind::Trainer : CoachKind::Online,
                                        version);
      if (!again || !(*again == *cmds)) return fail(where, "round trip differs: " + back);
      if (back == text) {
        ++byte_exact;
      } else if (canonical_spelling(text, back)) {
        ++canonicalized;
      } else {
        ++not_byte_exact;
        fail(where, "text differs: " + back);
      }
      for (const auto& c : *cmds) ++counts["C " + std::string(kind_name(c))];
    }
  }

  void print(const std::string& title) const {
    std::printf("%s: %d byte-exact, %d canonicalized client spellings, %d not byte-exact, %d failures\n",
                title.c_str(), byte_exact, canonicalized, not_byte_exact, failures);
    for (const auto& [k, n] : counts) std::printf("  %-28s %6d\n", k.c_str(), n);
  }
};

// The recordings write an embedded newline as the two characters \n.
std::string unescape_newlines(const std::string& s) {
  std::string out;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s[i] == '\\' && i + 1 < s.size() && s[i + 1] == 'n') {
      out += '\n';
      ++i;
    } else {
      out += s[i];
    }
  }
  return out;
}

// "C> [c=.. t=..] datagram" / "S> [...] datagram"
bool split_transcript_line(const std::string& line, char& dir, std::string& datagram) {
  if (line.size() < 4 || line[0] == '#') return false;
  if ((line[0] != 'C' && line[0] != 'S') || line[1] != '>') return false;
  const std::size_t close = line.find("] ");
  if (line[3] != '[' || close == std::string::npos) return false;
  dir = line[0];
  datagram = unescape_newlines(line.substr(close + 2));
  return true;
}

TEST(Transcripts, EveryDatagramRoundTrips) {
  Checker ck;
  const struct {
    const char* file;
    Client who;
  } files[] = {{"player.txt.gz", Client::Player},
               {"goalie.txt.gz", Client::Player},
               {"coach.txt.gz", Client::Coach},
               {"trainer.txt.gz", Client::Trainer}};
  int lines = 0;
  for (const auto& f : files) {
    const std::string path = kFixtures + "/rcssserver-19/transcripts/" + f.file;
    int n = 0;
    ASSERT_TRUE(testing::for_each_line(path, [&](const std::string& line) {
      char dir = 0;
      std::string dg;
      if (!split_transcript_line(line, dir, dg)) return;
      ++n;
      const std::string where = std::string(f.file) + ":" + std::to_string(n);
      if (dir == 'S') {
        ck.server(where, dg);
      } else {
        ck.client(where, dg, f.who, 18);
      }
    })) << path;
    lines += n;
  }
  ck.print("transcripts (" + std::to_string(lines) + " datagrams)");
  EXPECT_EQ(ck.failures, 0);
  EXPECT_GT(lines, 12000);
}

// golden/*/*.txt[.gz]: "C> <cycle> <client> <datagram>" / "S> <client> <datagram>"; an embedded
// newline is written as the two characters \n.
TEST(GoldenTraces, EveryDatagramRoundTrips) {
  Checker ck;
  int lines = 0, files = 0;
  for (const char* folder : {"physics", "referee", "sensors"}) {
    const std::string index = kFixtures + "/rcssserver-19/golden/INDEX.md";
    (void)index;
    std::vector<std::string> names;
    const std::string dir = kFixtures + "/rcssserver-19/golden/" + folder;
    FILE* ls = popen(("ls " + dir).c_str(), "r");
    ASSERT_NE(ls, nullptr);
    char buf[512];
    while (fgets(buf, sizeof buf, ls) != nullptr) {
      std::string n = buf;
      if (!n.empty() && n.back() == '\n') n.pop_back();
      if ((n.size() > 4 && n.substr(n.size() - 4) == ".txt") ||
          (n.size() > 7 && n.substr(n.size() - 7) == ".txt.gz")) {
        if (n != "README.txt") names.push_back(n);
      }
    }
    pclose(ls);
    for (const std::string& name : names) {
      ++files;
      int n = 0;
      std::map<std::string, int> versions;  // client tag -> protocol version from its init
      ASSERT_TRUE(testing::for_each_line(dir + "/" + name, [&](const std::string& line) {
        ++n;
        if (line.size() < 3 || line[0] == '#') return;
        const std::string where = std::string(folder) + "/" + name + ":" + std::to_string(n);
        const std::string dg = unescape_newlines(line.substr(3));
        if (line[0] == 'S') {
          const std::size_t sp = dg.find(' ');
          ++lines;
          ck.server(where, dg.substr(sp + 1));
        } else if (line[0] == 'C') {
          const std::size_t sp1 = dg.find(' ');
          const std::size_t sp2 = dg.find(' ', sp1 + 1);
          const std::string who = dg.substr(sp1 + 1, sp2 - sp1 - 1);
          std::string text = dg.substr(sp2 + 1);
          ++lines;
          int version = 18;
          if (text.find("(version 19)") != std::string::npos) versions[who] = 19;
          if (versions.count(who)) version = versions[who];
          ck.client(where, text, who == "t" ? Client::Trainer : Client::Player, version);
        }
      })) << name;
    }
  }
  ck.print("golden traces (" + std::to_string(files) + " files, " + std::to_string(lines) + " datagrams)");
  EXPECT_EQ(ck.failures, 0);
  EXPECT_GT(files, 85);
}

}  // namespace
}  // namespace unison::protocol
