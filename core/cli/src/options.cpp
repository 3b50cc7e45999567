#include "unison/cli/options.hpp"

#include <cstdio>
#include <fstream>
#include <iostream>
#include <sstream>

namespace unison::cli {

Expected<void> store_config_file(const std::string& path, const po::options_description& desc,
                                 po::variables_map& vm) {
  std::ifstream in(path);
  if (!in) return unexpected("cannot open the config file", path);
  // Line by line, so that an error names its line (Boost's own parser does not). Values already
  // in `vm` (the command line, or an earlier line) win, as with po::store.
  std::string line;
  for (int number = 1; std::getline(in, line); ++number) {
    const auto first = line.find_first_not_of(" \t\r");
    if (first == std::string::npos || line[first] == '#') continue;
    std::istringstream one(line);
    try {
      po::store(po::parse_config_file(one, desc), vm);
    } catch (const std::exception& e) {
      return unexpected(e.what(), path + ":" + std::to_string(number));
    }
  }
  return {};
}

std::optional<int> parse(const ParseSpec& spec, int argc, const char* const* argv, po::variables_map& vm) {
  const std::string program(spec.program);
  po::options_description all;
  if (spec.visible) all.add(*spec.visible);
  if (spec.hidden) all.add(*spec.hidden);
  const auto fail = [&](const std::string& what) {
    std::fprintf(stderr, "%s: %s (see --help)\n", program.c_str(), what.c_str());
    return 2;
  };
  try {
    po::command_line_parser parser(argc, argv);
    parser.options(all);
    if (spec.positional) parser.positional(*spec.positional);
    po::store(parser.run(), vm);
    if (vm.count("help")) {
      if (spec.visible) std::cout << *spec.visible << "\n";
      return 0;
    }
    if (!spec.config_option.empty() && vm.count(std::string(spec.config_option))) {
      const auto file = vm[std::string(spec.config_option)].as<std::string>();
      if (auto ok = store_config_file(file, all, vm); !ok) return fail(ok.error().to_string());
    }
    po::notify(vm);
  } catch (const std::exception& e) {
    return fail(e.what());
  }
  if (!spec.positional_name.empty() && !vm.count(std::string(spec.positional_name))) {
    if (spec.visible) std::cout << *spec.visible << "\n";
    return 2;
  }
  return std::nullopt;
}

Expected<LogLevel> parse_log_level(std::string_view text) {
  if (text == "debug") return LogLevel::Debug;
  if (text == "info") return LogLevel::Info;
  if (text == "warn") return LogLevel::Warn;
  if (text == "error") return LogLevel::Error;
  if (text == "off") return LogLevel::Off;
  return unexpected("log level '" + std::string(text) + "' is not debug, info, warn, error or off");
}

}  // namespace unison::cli
