#include "unison/test_support/golden_scenario.hpp"

#include <filesystem>
#include <variant>

#include "unison/test_support/fixture_trace.hpp"

namespace unison::test_support {

Expected<GoldenScenario> read_golden_scenario(const std::string& path) {
  auto lines = read_fixture_trace(path);
  if (!lines) return unexpected(lines.error());
  GoldenScenario sc;
  sc.name = std::filesystem::path(path).filename().string();
  sc.name = sc.name.substr(0, sc.name.find('.'));
  bool begun = false, have_params = false, have_type = false;
  std::vector<protocol::Fullstate> last_cycle;  // fullstates of the latest cycle before BEGIN
  for (const TraceLine& t : *lines) {
    const auto where = [&] { return path + ":" + std::to_string(t.line); };
    if (t.kind == TraceLine::Kind::Comment) {
      if (t.text.starts_with("SERVER_CMD")) {
        sc.server_cmd = "# " + t.text;
        sc.referee = t.text.find("coach_w_referee=true") != std::string::npos;
      } else if (t.text.starts_with("BEGIN scenario")) {
        begun = true;
        sc.initial = last_cycle;
      } else if (t.text.starts_with("END")) {
        break;
      }
      continue;
    }
    if (t.kind == TraceLine::Kind::FromServer) {
      // Only what a replay needs is typed: the parameters and the fullstates.
      if (!have_params && t.text.starts_with("(server_param ")) {
        auto m = protocol::parse_server_param(t.text);
        if (!m) return unexpected(m.error().to_string(), where());
        sc.sp = m->params;
        have_params = true;
      } else if (!have_type && t.text.starts_with("(player_type (id 0)")) {
        auto m = protocol::parse_player_type(t.text);
        if (!m) return unexpected(m.error().to_string(), where());
        sc.type0 = m->type;
        have_type = true;
      } else if (t.text.starts_with("(fullstate ")) {
        auto m = protocol::parse_server_message(t.text);
        if (!m) return unexpected(m.error().to_string(), where());
        auto& fs = std::get<protocol::Fullstate>(*m);
        if (!begun) {
          if (!last_cycle.empty() && last_cycle.back().time != fs.time) last_cycle.clear();
          last_cycle.push_back(std::move(fs));
        } else {
          ScenarioEvent e;
          e.kind = ScenarioEvent::Kind::Fullstate;
          e.line = t.line;
          e.client = t.client;
          e.fullstate = std::move(fs);
          sc.events.push_back(std::move(e));
        }
      }
      continue;
    }
    if (!begun) continue;
    if (t.is_trainer()) {
      auto cmds = protocol::parse_coach_commands(t.text, protocol::CoachKind::Trainer);
      if (!cmds) return unexpected(cmds.error().to_string(), where());
      for (protocol::CoachCommand& c : *cmds) {
        ScenarioEvent e;
        e.kind = ScenarioEvent::Kind::Trainer;
        e.line = t.line;
        e.client = t.client;
        e.trainer = std::move(c);
        sc.events.push_back(std::move(e));
      }
      continue;
    }
    auto cmds = protocol::parse_player_commands(t.text, 19);
    if (!cmds) return unexpected(cmds.error().to_string(), where());
    ScenarioEvent e;
    e.kind = ScenarioEvent::Kind::PlayerDatagram;
    e.line = t.line;
    e.client = t.client;
    e.commands = std::move(*cmds);
    e.datagram = t.text;
    sc.events.push_back(std::move(e));
  }
  if (!begun) return unexpected("no '# BEGIN scenario' line", path);
  if (!have_params) return unexpected("no (server_param ...)", path);
  if (sc.initial.empty()) return unexpected("no fullstate before the scenario", path);
  return sc;
}

}  // namespace unison::test_support
