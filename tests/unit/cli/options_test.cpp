// cli::parse, the option front of every Unison program: command line, --help, config files whose
// errors name file and line, positional arguments.
#include "unison/cli/options.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <vector>

namespace unison::cli {
namespace {

struct Program {
  std::string team = "Unison", config;
  int port = 6000;
  bool goalie = false;
  po::options_description desc{"test options"};
  Program() {
    desc.add_options()("help", "help")("team,t", po::value(&team)->default_value(team), "team")(
        "port,p", po::value(&port)->default_value(port), "port")(
        "goalie,g", po::bool_switch(&goalie), "goalie")("config", po::value(&config), "config file");
  }
  std::optional<int> run(std::vector<const char*> args) {
    args.insert(args.begin(), "prog");
    po::variables_map vm;
    return parse({.program = "prog", .visible = &desc, .config_option = "config"},
                 static_cast<int>(args.size()), args.data(), vm);
  }
};

std::string write_file(const std::string& name, const std::string& text) {
  const auto path = (std::filesystem::temp_directory_path() / name).string();
  std::ofstream(path) << text;
  return path;
}

TEST(CliParse, CommandLineHelpAndErrors) {
  Program p;
  EXPECT_EQ(p.run({"-t", "Solo", "-p", "6100", "-g"}), std::nullopt);
  EXPECT_EQ(p.team, "Solo");
  EXPECT_EQ(p.port, 6100);
  EXPECT_TRUE(p.goalie);
  EXPECT_EQ(Program().run({"--help"}), 0);
  EXPECT_EQ(Program().run({"--bogus"}), 2);
  EXPECT_EQ(Program().run({"--port", "many"}), 2);
}

TEST(CliParse, ConfigFileValuesYieldToTheCommandLine) {
  const auto path = write_file("unison_cli_ok.conf", "# a comment\n\nteam = FromFile\nport = 7000\n");
  Program p;
  EXPECT_EQ(p.run({"--config", path.c_str(), "-p", "6500"}), std::nullopt);
  EXPECT_EQ(p.team, "FromFile");
  EXPECT_EQ(p.port, 6500);
}

TEST(CliParse, ConfigFileErrorsNameFileAndLine) {
  const auto path = write_file("unison_cli_bad.conf", "team = A\n# fine\nspeed = 3\n");
  po::variables_map vm;
  Program p;
  const auto r = store_config_file(path, p.desc, vm);
  ASSERT_FALSE(r);
  std::printf("%s\n", r.error().to_string().c_str());
  EXPECT_EQ(r.error().where, path + ":3");
  EXPECT_NE(r.error().message.find("speed"), std::string::npos);
  EXPECT_EQ(Program().run({"--config", path.c_str()}), 2);
  const auto missing = store_config_file("/nonexistent/unison.conf", p.desc, vm);
  ASSERT_FALSE(missing);
  EXPECT_EQ(missing.error().where, "/nonexistent/unison.conf");
}

TEST(CliParse, PositionalArgumentsAreRequiredWhenNamed) {
  po::options_description visible("tool"), hidden;
  std::vector<std::string> files;
  visible.add_options()("help,h", "help")("json", "json");
  hidden.add_options()("files", po::value(&files));
  po::positional_options_description pos;
  pos.add("files", -1);
  const ParseSpec spec{.program = "tool",
                       .visible = &visible,
                       .hidden = &hidden,
                       .positional = &pos,
                       .positional_name = "files"};
  std::vector<const char*> args{"tool", "a.rcg", "--json", "b.rcl"};
  po::variables_map vm;
  EXPECT_EQ(parse(spec, static_cast<int>(args.size()), args.data(), vm), std::nullopt);
  EXPECT_EQ(files, (std::vector<std::string>{"a.rcg", "b.rcl"}));
  EXPECT_TRUE(vm.count("json"));
  std::vector<const char*> none{"tool"};
  po::variables_map vm2;
  EXPECT_EQ(parse(spec, 1, none.data(), vm2), 2);
}

TEST(CliLogLevel, NamesAndErrors) {
  EXPECT_EQ(*parse_log_level("debug"), LogLevel::Debug);
  EXPECT_EQ(*parse_log_level("warn"), LogLevel::Warn);
  EXPECT_EQ(*parse_log_level("off"), LogLevel::Off);
  EXPECT_FALSE(parse_log_level("loud"));
}

}  // namespace
}  // namespace unison::cli
