#pragma once
// One way for every Unison program to read its options (Boost.program_options):
//   - the command line, with positional arguments if the program takes any,
//   - `--help`, which prints the visible options to stdout,
//   - an optional config file (`--config FILE`, helios-base style `name = value` lines, `#`
//     comments) whose values count only where the command line gave none; an error in it names
//     the file and the line,
//   - errors printed as "<program>: <problem> (see --help)".

#include <optional>
#include <string>
#include <string_view>

#include <boost/program_options.hpp>

#include "unison/base/expected.hpp"
#include "unison/base/logger.hpp"

namespace unison::cli {

namespace po = boost::program_options;

struct ParseSpec {
  std::string_view program{};                        ///< e.g. "unison-player"
  const po::options_description* visible = nullptr;  ///< printed by --help
  const po::options_description* hidden = nullptr;   ///< e.g. the positional file list
  const po::positional_options_description* positional = nullptr;
  std::string_view config_option{};    ///< the option naming a config file ("config"), empty: none
  std::string_view positional_name{};  ///< with positional: no such argument prints the help, exit 2
};

/// Parses into `vm` (and the variables bound to the options). Returns std::nullopt when the
/// program should go on, else the exit status: 0 after --help, 2 after a printed error.
[[nodiscard]] std::optional<int> parse(const ParseSpec& spec, int argc, const char* const* argv,
                                       po::variables_map& vm);

/// Stores the `name = value` lines of `path` for the options of `desc` into `vm` (values already
/// in `vm` win). The error says "path:line: problem".
Expected<void> store_config_file(const std::string& path, const po::options_description& desc,
                                 po::variables_map& vm);

/// "debug" | "info" | "warn" | "error" | "off".
Expected<LogLevel> parse_log_level(std::string_view text);

}  // namespace unison::cli
