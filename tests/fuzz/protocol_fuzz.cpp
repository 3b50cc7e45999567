// libFuzzer target: the s-expression lexer/tree and every message parser of core/protocol must
// return a value or an error for any input (truncated, unbalanced, huge, binary), never crash.
// When a parse succeeds, serializing and parsing again must give an equal message.

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>
#include <string_view>

#include "unison/protocol/client_messages.hpp"
#include "unison/protocol/server_messages.hpp"
#include "unison/protocol/sexpr.hpp"

using namespace unison::protocol;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);

  Lexer lex(text);
  for (Token t = lex.next(); t.kind != TokenKind::End && t.kind != TokenKind::Error; t = lex.next()) {
  }
  SExprTree tree;
  (void)tree.parse(text);

  if (auto m = parse_server_message(text)) {
    const std::string back = to_string(*m);
    auto again = parse_server_message(back);
    if (!again) std::abort();
    // Re-serializing the re-parse must be stable (numbers may have been rounded to 6 digits once).
    if (to_string(*again) != back) std::abort();
  }
  if (auto c = parse_player_commands(text)) {
    const std::string back = to_string(*c);
    auto again = parse_player_commands(back);
    if (!again || to_string(*again) != back) std::abort();
  }
  for (CoachKind k : {CoachKind::Online, CoachKind::Trainer}) {
    if (auto c = parse_coach_commands(text, k)) {
      const std::string back = to_string(*c);
      auto again = parse_coach_commands(back, k);
      if (!again || to_string(*again) != back) std::abort();
    }
  }
  (void)parse_see(text);
  (void)parse_sense_body(text);
  return 0;
}
