#pragma once
// Test helper: replays a recorded transcript or golden trace into a WorldModel.

#include <deque>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "unison/logio/text_file.hpp"
#include "unison/protocol/client_messages.hpp"
#include "unison/protocol/server_messages.hpp"
#include "unison/worldmodel/world_model.hpp"

namespace unison::testing {

/// The body command and turn_neck of one client datagram.
inline std::pair<std::optional<BodyCommand>, std::optional<TurnNeck>> body_and_neck(
    std::string_view datagram) {
  std::pair<std::optional<BodyCommand>, std::optional<TurnNeck>> out;
  auto cmds = protocol::parse_player_commands(datagram);
  if (!cmds) return out;
  for (const auto& c : *cmds) {
    std::visit(
        [&](const auto& x) {
          using T = std::decay_t<decltype(x)>;
          if constexpr (std::is_same_v<T, Dash> || std::is_same_v<T, Turn> || std::is_same_v<T, Kick> ||
                        std::is_same_v<T, Tackle> || std::is_same_v<T, Catch> || std::is_same_v<T, Move>) {
            if (!out.first) out.first = BodyCommand{x};
          } else if constexpr (std::is_same_v<T, TurnNeck>) {
            if (!out.second) out.second = x;
          }
        },
        c);
  }
  return out;
}

inline std::vector<std::string> read_lines(const std::string& path) {
  std::vector<std::string> v;
  auto r = logio::LineReader::open(path);
  if (!r) return v;
  while (auto l = r->next()) v.emplace_back(*l);
  return v;
}

}  // namespace unison::testing
