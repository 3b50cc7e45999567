// Options: every table field reachable by name, config files with file:line errors, --help.
#include "unison/server/options.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

namespace unison::server {
namespace {

Expected<Options> parse(std::vector<std::string_view> args) {
  return parse_command_line(std::span<const std::string_view>(args));
}

TEST(Options, DefaultsAreRcssserversAndOurs) {
  auto o = parse({});
  ASSERT_TRUE(o) << o.error().to_string();
  EXPECT_EQ(o->server, ServerParams{});
  EXPECT_EQ(o->server.port, 6000);
  EXPECT_EQ(o->server.half_time, 300);
  EXPECT_EQ(o->server.game_log_version, 6);
  EXPECT_EQ(o->mini.bind, "127.0.0.1");
  EXPECT_EQ(o->mini.synch_timeout_ms, 1250);
  EXPECT_EQ(o->mini.synch_max_misses, 20);
  EXPECT_FALSE(o->help);
}

TEST(Options, RcssserverSyntax) {
  auto o =
      parse({"server::synch_mode=true", "server::auto_mode=on", "server::half_time=5",
             "server::team_l_start=./start.sh -t A", "player::random_seed=42", "mini::seed=7",
             "--server::nr_extra_halfs", "0", "--mini::comm_drop=0.25", "server::game_log_dir='/tmp/x y'"});
  ASSERT_TRUE(o) << o.error().to_string();
  EXPECT_TRUE(o->server.synch_mode);
  EXPECT_TRUE(o->server.auto_mode);
  EXPECT_EQ(o->server.half_time, 5);
  EXPECT_EQ(o->server.team_l_start, "./start.sh -t A");
  EXPECT_EQ(o->player.random_seed, 42);
  EXPECT_EQ(o->mini.seed, 7);
  EXPECT_EQ(o->server.nr_extra_halfs, 0);
  EXPECT_DOUBLE_EQ(o->mini.comm_drop, 0.25);
  EXPECT_EQ(o->server.game_log_dir, "/tmp/x y");
}

// Every field of every table can be set by its name and read back: the table is the only source.
TEST(Options, EveryTableFieldIsAnOption) {
  Options o;
  int n = 0;
  auto probe = [&](std::string_view group, std::string_view name, const auto& field) {
    using T = std::decay_t<decltype(field)>;
    std::string full = std::string(group) + "::" + std::string(name);
    std::string value;
    if constexpr (std::is_same_v<T, bool>)
      value = field ? "false" : "true";
    else if constexpr (std::is_same_v<T, std::string>)
      value = "offside";  // SPEC §0.1: a string, not a bool
    else
      value = "3";
    auto r = set_option(o, full, value, "test");
    ASSERT_TRUE(r) << full << ": " << r.error().to_string();
    auto back = get_option(o, full);
    ASSERT_TRUE(back);
    EXPECT_NE(back->find(std::is_same_v<T, bool> ? value.substr(0, 1) : value), std::string::npos) << full;
    ++n;
  };
  ServerParams sp;
  sp.for_each([&](std::string_view name, const auto& f) { probe("server", name, f); });
  PlayerParams pp;
  pp.for_each([&](std::string_view name, const auto& f) { probe("player", name, f); });
  MiniParams mp;
  mp.for_each([&](std::string_view name, const auto& f) { probe("mini", name, f); });
  std::printf("options: %d table fields set and read back by name\n", n);
  EXPECT_GT(n, 230);
}

TEST(Options, Errors) {
  auto unknown = parse({"server::prot=6000"});
  ASSERT_FALSE(unknown);
  EXPECT_NE(unknown.error().to_string().find("unknown option 'server::prot'"), std::string::npos);
  auto bad_int = parse({"server::port=abc"});
  ASSERT_FALSE(bad_int);
  EXPECT_NE(bad_int.error().to_string().find("'abc' is not an integer"), std::string::npos);
  auto bad_bool = parse({"server::synch_mode=offside"});
  ASSERT_FALSE(bad_bool);
  EXPECT_NE(bad_bool.error().to_string().find("not a boolean"), std::string::npos);
  EXPECT_FALSE(parse({"server::ball_decay=nan"}));
  EXPECT_FALSE(parse({"server::port=6000x"}));
  EXPECT_FALSE(parse({"synch_mode=true"}));      // no group
  EXPECT_FALSE(parse({"server::synch_mode"}));   // no value
  EXPECT_FALSE(parse({"mini::comm_drop=1.5"}));  // validate()
  EXPECT_FALSE(parse({"server::game_log_version=3"}));
  EXPECT_FALSE(parse({"--config"}));
  EXPECT_FALSE(parse({"--config", "/nonexistent/file.conf"}));
}

TEST(Options, ConfigFileErrorsNameFileAndLine) {
  Options o;
  const std::string text =
      "# a comment\n"
      "server::synch_mode = true   # trailing comment\n"
      "\n"
      "server::game_log_fixed_name = \"a # b\"\n"
      "mini::bind=0.0.0.0\n";
  ASSERT_TRUE(apply_config_text(o, text, "x.conf"));
  EXPECT_TRUE(o.server.synch_mode);
  EXPECT_EQ(o.server.game_log_fixed_name, "a # b");
  EXPECT_EQ(o.mini.bind, "0.0.0.0");
  auto bad = apply_config_text(o, "server::port = 1\nserver::nosuch = 2\n", "y.conf");
  ASSERT_FALSE(bad);
  EXPECT_EQ(bad.error().where, "y.conf:2");
  auto no_eq = apply_config_text(o, "\n\nserver::port 1\n", "z.conf");
  ASSERT_FALSE(no_eq);
  EXPECT_EQ(no_eq.error().where, "z.conf:3");
}

TEST(Options, ConfigFileThenCommandLineOverrides) {
  const std::string path = ::testing::TempDir() + "unison_options_test.conf";
  {
    std::ofstream f(path);
    f << "server::half_time = 10\nserver::synch_mode = on\n";
  }
  auto o = parse({"--config", path, "server::half_time=20"});
  ASSERT_TRUE(o) << o.error().to_string();
  EXPECT_EQ(o->server.half_time, 20);
  EXPECT_TRUE(o->server.synch_mode);
  ASSERT_EQ(o->config_files.size(), 1u);
  std::remove(path.c_str());
}

TEST(Options, HelpListsEveryOption) {
  auto o = parse({"--help"});
  ASSERT_TRUE(o);
  EXPECT_TRUE(o->help);
  const std::string h = help_text();
  int n = 0;
  ServerParams{}.for_each([&](std::string_view name, const auto&) {
    EXPECT_NE(h.find("server::" + std::string(name) + "="), std::string::npos) << name;
    ++n;
  });
  PlayerParams{}.for_each([&](std::string_view name, const auto&) {
    EXPECT_NE(h.find("player::" + std::string(name) + "="), std::string::npos) << name;
    ++n;
  });
  EXPECT_NE(h.find("mini::synch_timeout_ms=<int>  (default 1250)"), std::string::npos);
  EXPECT_NE(h.find("server::port=<int>  (default 6000)"), std::string::npos);
  std::printf("help: %d rcssserver options listed, %zu bytes\n", n, h.size());
}

}  // namespace
}  // namespace unison::server
