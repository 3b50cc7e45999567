#include "unison/server/session.hpp"

#include <cctype>

#include "unison/protocol/sexpr.hpp"

namespace unison::server {
namespace {

bool scanset_char(char c) {
  const auto u = static_cast<unsigned char>(c);
  return std::isalnum(u) || (u >= 0x2B && u <= 0x5F);
}

int index(Side s) { return s == Side::Left ? 0 : 1; }

}  // namespace

bool valid_team_name(std::string_view name) {
  if (name.empty() || name.size() > 15) return false;
  for (char c : name)
    if (!scanset_char(c)) return false;
  return true;
}

// rcssserver: strncmp("(init ") first, then sscanf(" ( init %15[+-_a-zA-Z0-9] %n") and a loop over
// "(version V)" / "(goalie)". We read the same grammar through the s-expression tree.
Expected<InitRequest> parse_player_init(std::string_view datagram) {
  const std::string_view text = protocol::truncate_at_nul(datagram);
  if (!text.starts_with("(init ") && !text.starts_with("(init\t") && !text.starts_with("(init\n"))
    return unexpected("unknown_command");
  protocol::SExprTree tree;
  if (!tree.parse(text) || tree.size() != 1) return unexpected("illegal_command_form");
  const protocol::SExpr list = tree[0];
  protocol::SExpr name = list[1];
  if (!name.valid() || !name.is_atom()) return unexpected("illegal_teamname");
  if (!valid_team_name(name.text())) return unexpected("illegal_teamname_or_too_long_teamname");
  InitRequest req;
  req.team = std::string(name.text());
  for (protocol::SExpr opt = name.next(); opt.valid(); opt = opt.next()) {
    if (!opt.is_list()) return unexpected("illegal_command_form");
    if (opt.head() == "goalie" && opt.size() == 1) {
      req.goalie = true;
    } else if (opt.head() == "version" && opt.size() == 2) {
      const auto v = opt[1].as_double();
      if (!v) return unexpected("illegal_command_form");
      req.version = *v;
    } else {
      return unexpected("illegal_command_form");
    }
  }
  return req;
}

std::optional<ReconnectRequest> parse_reconnect(std::string_view datagram) {
  const std::string_view text = protocol::truncate_at_nul(datagram);
  if (!text.starts_with("(reconnect")) return std::nullopt;
  ReconnectRequest r;
  protocol::SExprTree tree;
  if (!tree.parse(text) || tree.size() != 1 || tree[0].head() != "reconnect") return r;
  const protocol::SExpr list = tree[0];
  if (list.size() >= 2) r.team = std::string(list[1].text());
  if (list.size() == 3) {
    if (auto u = list[2].as_int()) r.unum = static_cast<Unum>(*u);
  }
  return r;
}

Expected<TeamRegistry::Joined> TeamRegistry::join(const InitRequest& req) {
  std::optional<Side> side = side_of(req.team);
  if (!side) {
    if (names_[0].empty())
      side = Side::Left;
    else if (names_[1].empty())
      side = Side::Right;
    else
      return unexpected("no_more_team");
    names_[index(*side)] = req.team;  // registered even if the rest fails (E4)
  }
  const char* full = "no_more_player_or_goalie_or_illegal_client_version";
  if (req.version < 1.0 || req.version > kMaxProtocolVersion) return unexpected(full);
  auto& slots = slots_[index(*side)];
  if (req.goalie)
    for (const Slot& s : slots)
      if (s.used && s.goalie) return unexpected(full);
  for (int i = 0; i < kMaxPlayers; ++i) {
    if (slots[i].used) continue;
    slots[i] = Slot{true, true, req.goalie};
    return Joined{PlayerId{*side, i + 1}, req.goalie};
  }
  return unexpected(full);
}

Expected<PlayerId> TeamRegistry::reconnect(const ReconnectRequest& req, PlayMode mode) const {
  if (mode == PlayMode::PlayOn) return unexpected("cannot_reconnect_while_playon");
  const auto side = side_of(req.team);
  if (!side || !req.unum || *req.unum < 1 || *req.unum > kMaxPlayers)
    return unexpected("no_such_team_or_player");
  const PlayerId id{*side, *req.unum};
  if (!used(id)) return unexpected("no_such_team_or_player");
  return id;
}

void TeamRegistry::leave(PlayerId id) {
  if (id.unum >= 1 && id.unum <= kMaxPlayers && id.side != Side::Neutral)
    slots_[index(id.side)][id.unum - 1].connected = false;
}

std::optional<Side> TeamRegistry::side_of(std::string_view team) const {
  if (!team.empty() && names_[0] == team) return Side::Left;
  if (!team.empty() && names_[1] == team) return Side::Right;
  return std::nullopt;
}

bool TeamRegistry::used(PlayerId id) const {
  if (id.unum < 1 || id.unum > kMaxPlayers || id.side == Side::Neutral) return false;
  return slots_[index(id.side)][id.unum - 1].used;
}

int TeamRegistry::size(Side s) const {
  int n = 0;
  for (const Slot& sl : slots_[index(s)]) n += sl.used ? 1 : 0;
  return n;
}

}  // namespace unison::server
