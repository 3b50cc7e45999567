// The world-model replay behind unison-wmreplay (world_model_replay.hpp).
#include "unison/app/world_model_replay.hpp"

#include <array>
#include <cstdio>
#include <filesystem>
#include <string>
#include <string_view>
#include <variant>

#include "unison/app/decision_log.hpp"
#include "unison/logio/text_file.hpp"
#include "unison/protocol/client_messages.hpp"
#include "unison/protocol/server_messages.hpp"

namespace unison {
namespace {

/// The body command and turn_neck of one sent datagram (what WorldModel::on_commands_sent takes).
std::pair<std::optional<BodyCommand>, std::optional<TurnNeck>> body_and_neck(std::string_view text,
                                                                             int version) {
  std::pair<std::optional<BodyCommand>, std::optional<TurnNeck>> out;
  auto cmds = protocol::parse_player_commands(text, version);
  if (!cmds) return out;
  for (const auto& c : *cmds)
    std::visit(
        [&](const auto& x) {
          using T = std::decay_t<decltype(x)>;
          if constexpr (std::is_constructible_v<BodyCommand, T> && !std::is_same_v<T, TurnNeck>) {
            if (!out.first) out.first = BodyCommand{x};
          } else if constexpr (std::is_same_v<T, TurnNeck>) {
            if (!out.second) out.second = x;
          }
        },
        c);
  return out;
}

/// "Unison-7.msgs[.gz]" -> ("Unison", 7).
std::optional<std::pair<std::string, Unum>> team_unum(const std::string& path) {
  std::string name = std::filesystem::path(path).filename().string();
  const auto dot = name.find(".msgs");
  const auto dash = name.rfind('-', dot);
  if (dot == std::string::npos || dash == std::string::npos) return std::nullopt;
  try {
    return std::pair{name.substr(0, dash),
                     static_cast<Unum>(std::stoi(name.substr(dash + 1, dot - dash - 1)))};
  } catch (const std::exception&) {
    return std::nullopt;
  }
}

}  // namespace

bool set_world_model_field(WorldModelConfig& c, const std::string& name, double v) {
  struct Number {
    std::string_view name;
    double WorldModelConfig::*field;
  };
  static constexpr std::array<Number, 12> kNumbers{{
      {"ball_vel_sigma_growth", &WorldModelConfig::ball_vel_sigma_growth},
      {"ball_pos_sigma_growth", &WorldModelConfig::ball_pos_sigma_growth},
      {"kick_reach", &WorldModelConfig::kick_reach},
      {"kick_vel_sigma", &WorldModelConfig::kick_vel_sigma},
      {"ball_gate_chi2", &WorldModelConfig::ball_gate_chi2},
      {"kick_reset_sigma", &WorldModelConfig::kick_reset_sigma},
      {"own_kick_sigma_rate", &WorldModelConfig::own_kick_sigma_rate},
      {"heard_pos_sigma_base", &WorldModelConfig::heard_pos_sigma_base},
      {"heard_pos_sigma_rate", &WorldModelConfig::heard_pos_sigma_rate},
      {"heard_vel_sigma_base", &WorldModelConfig::heard_vel_sigma_base},
      {"heard_vel_sigma_rate", &WorldModelConfig::heard_vel_sigma_rate},
      {"heard_nearer_factor", &WorldModelConfig::heard_nearer_factor},
  }};
  for (const auto& n : kNumbers)
    if (n.name == name) {
      c.*n.field = v;
      return true;
    }
  if (name == "heard_defers_to_own") {
    c.heard_defers_to_own = v != 0.0;
  } else if (name == "soft_reset_after_heard") {
    c.soft_reset_after_heard = v != 0.0;
  } else if (name == "kick_noise_before_move") {
    c.kick_noise_before_move = v != 0.0;
  } else {
    return false;
  }
  return true;
}

Expected<int> replay_world_model(const std::string& path, const std::string& out_dir,
                                 std::span<const std::pair<std::string, double>> sets) {
  const auto who = team_unum(path);
  if (!who) return unexpected(path + ": not named <team>-<unum>.msgs[.gz]");
  auto reader = logio::LineReader::open(path);
  if (!reader) return unexpected(reader.error());
  std::optional<WorldModel> wm;
  std::optional<DecisionLog> dlog;
  int version = 18, records = 0, line_no = 0;
  bool comm = true, goalie = false;
  while (auto line = reader->next()) {
    ++line_no;
    const std::string_view l = *line;
    if (l.rfind("# version ", 0) == 0) {
      int g = 0, c = 1, k = 0;
      if (std::sscanf(std::string(l).c_str(), "# version %d gaussian %d comm %d goalie %d", &version, &g, &c,
                      &k) < 1)
        return unexpected(path + ":" + std::to_string(line_no) + ": bad header");
      comm = c != 0;
      WorldModelConfig cfg;
      cfg.protocol_version = version;
      cfg.gaussian_see = g != 0;
      for (const auto& [name, v] : sets) set_world_model_field(cfg, name, v);
      goalie = k != 0;
      wm.emplace(cfg);
      wm->set_team_name(who->first);
      wm->set_identity(Side::Left, who->second, goalie);
      auto d = DecisionLog::open(out_dir, who->first, who->second);
      if (!d) return unexpected(d.error());
      dlog.emplace(std::move(*d));
      continue;
    }
    if (!wm || l.size() < 2) continue;
    const std::string_view text = l.substr(2);
    if (l[0] == '<') {
      auto msg = protocol::parse_server_message(text, version);
      if (!msg || std::holds_alternative<protocol::Think>(*msg)) continue;
      if (const auto* h = std::get_if<protocol::Hear>(&*msg);
          !comm && h && h->from == protocol::Hear::From::Teammate)
        continue;  // --comm=off: as the live player, never fused
      const bool init = std::holds_alternative<protocol::InitReply>(*msg);
      wm->update(*msg);
      if (init) wm->set_identity(wm->side(), who->second, goalie);
    } else if (l[0] == '>') {
      const auto [body, neck] = body_and_neck(text, version);
      wm->on_commands_sent(body, neck);
      Decision d;
      d.comm = comm;
      dlog->write(*wm, d, text);
      ++records;
    }
  }
  if (dlog) dlog->flush();
  return records;
}

}  // namespace unison
