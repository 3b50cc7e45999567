#pragma once
// TEST-ONLY: the recordings of tests/fixtures/rcssserver-19/golden (physics, referee,
// sensors), read through core/logio (plain or gzip) and core/protocol (every datagram typed).
//
// File format (golden/*/README.txt): comment lines "# ...", server-to-client lines
// "S> CLIENT DATAGRAM" and client-to-server lines "C> CYCLE CLIENT DATAGRAM", where CLIENT is
// "t" (trainer), "l1".."l11", "r1".."r11".

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "unison/base/expected.hpp"
#include "unison/base/ids.hpp"

namespace unison::test_support {

struct TraceLine {
  enum class Kind { Comment, FromServer, FromClient };
  Kind kind = Kind::Comment;
  int line = 0;                  ///< 1-based line number in the file
  std::string client{};          ///< "t", "l1", ... (empty for comments)
  std::optional<Cycle> cycle{};  ///< FromClient: the cycle the harness sent it in
  std::string text{};            ///< the datagram, or the comment without "# "
  [[nodiscard]] bool is_trainer() const { return client == "t"; }
};

/// Every line of a text file, plain or gzip (core/logio), without the '\n'; empty when the file
/// cannot be read (the tests then fail on the missing content).
std::vector<std::string> read_text_lines(const std::string& path);
/// The whole text file, plain or gzip, its lines ended by '\n'; empty when it cannot be read.
std::string read_text(const std::string& path);

/// Every line of a recording. Errors name "file:line".
Expected<std::vector<TraceLine>> read_fixture_trace(const std::string& path);

/// The recorded datagram of a session transcript line ("... bytes=TEXT") with its escapes undone:
/// backslash-n (newline), two backslashes (one) and backslash-x-HH (a non-printable byte).
std::string unescape_bytes(std::string_view s);

/// The value of "key=VALUE" in a session transcript line (up to the next space); empty if absent.
std::string transcript_field(const std::string& line, const std::string& key);

/// The port of "ADDRESS:PORT".
int port_of(const std::string& addr);

/// "l1" -> (Left, 1); nullopt for the trainer or anything else.
std::optional<PlayerId> client_player(std::string_view client);

}  // namespace unison::test_support
