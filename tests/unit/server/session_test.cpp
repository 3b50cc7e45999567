// Init-port handling replayed against rcssserver 19's recorded replies (golden/errors/errors.txt):
// every datagram sent to port 6000 in the runs E1, E4, E5 by a socket that is not yet connected
// goes through parse_player_init / parse_reconnect / TeamRegistry, and the replies must be the
// recorded ones, byte for byte.
#include "unison/server/session.hpp"
#include "unison/test_support/fixture_trace.hpp"

#include <gtest/gtest.h>
#include <sstream>

#include <cstdio>
#include <fstream>
#include <map>
#include <set>
#include <string>
#include <vector>

namespace unison::server {
namespace {

using test_support::transcript_field;
using test_support::unescape_bytes;

struct Probe {
  std::string run, label, from, to, payload;
  std::vector<std::string> replies;  ///< datagrams received on the sending socket (NUL stripped)
};

std::vector<Probe> load_probes() {
  std::istringstream in(test_support::read_text(std::string(UNISON_FIXTURES_DIR) +
                                                "/rcssserver-19/golden/errors/errors.txt.gz"));
  std::vector<Probe> out;
  std::string line, run;
  while (std::getline(in, line)) {
    if (line.starts_with("RUN "))
      run = line.substr(4);
    else if (line.starts_with("### "))
      out.push_back(Probe{run, line.substr(4), {}, {}, {}, {}});
    else if (line.starts_with("SEND ") && !out.empty()) {
      out.back().from = transcript_field(line, "from");
      out.back().to = transcript_field(line, "to");
      out.back().payload = unescape_bytes(line.substr(line.find("bytes=") + 6));
    } else if (line.starts_with("RECV on=") && !out.empty() &&
               transcript_field(line, "on") == out.back().from) {
      std::string b = unescape_bytes(line.substr(line.find("bytes=") + 6));
      while (!b.empty() && b.back() == '\0') b.pop_back();
      out.back().replies.push_back(b);
    }
  }
  return out;
}

TEST(Session, InitPortRepliesMatchRcssserver) {
  const auto probes = load_probes();
  ASSERT_GT(probes.size(), 100u) << "errors.txt not found";
  std::map<std::string, TeamRegistry> registries;
  std::map<std::string, std::set<std::string>> connected;      // run -> sockets with a player
  std::map<std::string, std::map<std::string, PlayerId>> who;  // run -> socket -> player
  int checked = 0, skipped = 0;
  for (const auto& p : probes) {
    if (p.run.rfind("E1", 0) != 0 && p.run.rfind("E4", 0) != 0 && p.run.rfind("E5", 0) != 0) continue;
    auto& reg = registries[p.run];
    auto& conn = connected[p.run];
    if (p.payload == std::string("(bye)") + '\0' && who[p.run].count(p.from)) {
      reg.leave(who[p.run][p.from]);
      continue;
    }
    if (p.to != "127.0.0.1:6000" || conn.count(p.from)) {
      ++skipped;
      continue;
    }
    std::vector<std::string> mine;
    // Only the init-related part of each reply list is ours to check: the server_param etc.
    // that follow an init reply come from core/protocol serializers.
    if (auto rc = parse_reconnect(p.payload)) {
      if (!rc->unum) mine.push_back("(error illegal_command_form)");
      auto r = reg.reconnect(*rc, PlayMode::BeforeKickOff);
      if (r) {
        mine.push_back(std::string("(reconnect ") + side_char(r->side) + " before_kick_off)");
        conn.insert(p.from);
      } else {
        mine.push_back("(error " + r.error().message + ")");
      }
    } else {
      auto req = parse_player_init(p.payload);
      if (!req) {
        mine.push_back("(error " + req.error().message + ")");
      } else {
        auto j = reg.join(*req);
        if (!j) {
          mine.push_back("(error " + j.error().message + ")");
        } else {
          mine.push_back(std::string("(init ") + side_char(j->id.side) + " " + std::to_string(j->id.unum) +
                         " before_kick_off)");
          conn.insert(p.from);
          who[p.run][p.from] = j->id;
        }
      }
    }
    ASSERT_GE(p.replies.size(), mine.size()) << p.label;
    for (std::size_t i = 0; i < mine.size(); ++i) EXPECT_EQ(mine[i], p.replies[i]) << p.run << " " << p.label;
    ++checked;
  }
  std::printf(
      "session: %d init-port probes replayed with rcssserver's exact replies (%d other probes skipped)\n",
      checked, skipped);
  EXPECT_GT(checked, 40);
}

TEST(Session, TeamNameScansetIsARange) {
  EXPECT_TRUE(valid_team_name("A.b/c:<=>?@[]^"));
  EXPECT_TRUE(valid_team_name("1+2=3"));
  EXPECT_TRUE(valid_team_name("ABCDEFGHIJKLMNO"));
  EXPECT_FALSE(valid_team_name("ABCDEFGHIJKLMNOP"));
  EXPECT_FALSE(valid_team_name("Te!m"));
  EXPECT_FALSE(valid_team_name(""));
  TeamRegistry reg;
  ASSERT_TRUE(reg.join({"A", 18, false}));
  EXPECT_EQ(reg.reconnect({"A", 1}, PlayMode::PlayOn).error().message, "cannot_reconnect_while_playon");
  EXPECT_EQ(reg.reconnect({"A", 1}, PlayMode::BeforeKickOff).value(), (PlayerId{Side::Left, 1}));
}

}  // namespace
}  // namespace unison::server
