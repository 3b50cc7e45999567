#include "unison/server/substitution.hpp"

#include <fmt/core.h>

#include <algorithm>

namespace unison::server {

std::string change_player_type_message(PlayerId id, int type, Side told) {
  if (told == id.side) return fmt::format("(change_player_type {} {})", id.unum, type);
  return fmt::format("(change_player_type {})", id.unum);
}

void TypeBook::add_player(Unum u) {
  if (members_.count(u)) return;
  members_[u] = Member{};
  ++on_field_[-1];
}

bool TypeBook::has_player(Unum u) const { return members_.count(u) != 0; }

bool TypeBook::substituted(Unum u) const {
  auto it = members_.find(u);
  return it != members_.end() && it->second.substituted;
}

int TypeBook::type_of(Unum u) const {
  auto it = members_.find(u);
  return it == members_.end() ? 0 : it->second.type;
}

int TypeBook::on_field(int type) const {
  auto it = on_field_.find(type);
  return it == on_field_.end() ? 0 : it->second;
}

int TypeBook::used(int type) const {
  auto it = used_.find(type);
  return it == used_.end() ? 0 : it->second;
}

void TypeBook::substitute(Unum u, int type, Cycle time) {
  auto it = members_.find(u);
  if (it == members_.end()) return;
  Member& m = it->second;
  const int old = m.substituted ? m.type : -1;
  if (on_field_[old] > 0) --on_field_[old];
  ++on_field_[type];
  m.type = type;
  m.substituted = true;
  if (time > 0) {  // after the first kick-off
    ++subs_;
    ++used_[type];
  }
}

std::vector<std::pair<Unum, int>> TypeBook::assign_default_types(const PlayerParams& pp,
                                                                 const ServerParams& sp,
                                                                 std::optional<Unum> goalie) {
  on_field_.clear();
  used_.clear();
  for (const auto& [u, m] : members_) {
    const int t = m.substituted ? m.type : -1;
    ++on_field_[t];
    ++used_[t];
  }
  std::vector<std::pair<Unum, int>> changes;
  if (pp.allow_mult_default_type || (sp.nr_normal_halfs == 0 && sp.nr_extra_halfs == 0)) return changes;
  std::vector<Unum> order;
  if (goalie && members_.count(*goalie)) order.push_back(*goalie);
  for (const auto& [u, m] : members_)
    if (!goalie || u != *goalie) order.push_back(u);
  for (Unum u : order) {
    Member& m = members_[u];
    const int old = m.substituted ? m.type : -1;
    if (old >= 0 && used_[old] <= pp.pt_max) continue;
    for (int type = 0; type < pp.player_types; ++type) {
      if (used_[type] >= pp.pt_max) continue;
      ++on_field_[type];
      ++used_[type];
      --on_field_[old];
      --used_[old];
      if (m.type != type || !m.substituted) {
        // rcssserver announces the change only when the type id differs; an unsubstituted
        // player of type 0 given type 0 just becomes "substituted" silently.
        if (m.type != type) changes.emplace_back(u, type);
        m.type = type;
        m.substituted = true;
      }
      break;
    }
  }
  return changes;
}

std::optional<std::string> online_substitution_refusal(const TypeBook& book, const PlayerParams& pp,
                                                       const ServerParams& sp, PlayMode mode, Cycle time,
                                                       Unum unum, int type) {
  if (mode == PlayMode::PlayOn) return "(warning cannot_sub_while_playon)";
  if (sp.half_time >= 0) {
    const int regular = sp.half_time_cycles() * sp.nr_normal_halfs +
                        sp.extra_half_time * 1000 / sp.simulator_step * sp.nr_extra_halfs;
    if (time >= regular) return "(warning cannot_sub_while_penalty_shootouts)";
  }
  if (book.subs() >= pp.subs_max) return "(warning no_subs_left)";
  if (type < 0 || type >= pp.player_types) return "(error out_of_range_player_type)";
  const bool default_free = type == 0 && pp.allow_mult_default_type;
  if (book.used(type) > 0 && !default_free && book.used(type) >= pp.pt_max)
    return "(warning no_left_of_that_type)";
  if (!book.has_player(unum)) return "(warning no_such_player)";
  if (!default_free && book.on_field(type) >= pp.pt_max) {
    if (!(book.substituted(unum) && book.type_of(unum) == type)) return "(warning max_of_that_type_on_field)";
  }
  return std::nullopt;
}

}  // namespace unison::server
