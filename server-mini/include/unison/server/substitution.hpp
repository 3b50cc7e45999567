#pragma once
// Heterogeneous player-type bookkeeping of one team and the substitution rules of rcssserver 19
// (team.cpp Team::substitute / assignPlayerTypes, coach.cpp OnlineCoach::change_player_type).
//
// Counts: a player that was never substituted counts as type -1 ("no type chosen"), though it
// plays as the default type 0. Substitutions before the first kick-off (time 0) are free; from
// then on each one counts against player::subs_max and adds to the type's "used" count, which
// player::pt_max caps (type 0 is exempt when player::allow_mult_default_type).

#include <array>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "unison/base/ids.hpp"
#include "unison/model/params.hpp"
#include "unison/model/play_mode.hpp"

namespace unison::server {

class TypeBook {
 public:
  /// A player joined the team (not substituted).
  void add_player(Unum u);
  [[nodiscard]] bool has_player(Unum u) const;
  [[nodiscard]] bool substituted(Unum u) const;
  /// The type the player plays as (0 until substituted).
  [[nodiscard]] int type_of(Unum u) const;
  /// Players now on the field with this type (-1: not substituted).
  [[nodiscard]] int on_field(int type) const;
  /// Type uses counted since the kick-off (-1 included).
  [[nodiscard]] int used(int type) const;
  [[nodiscard]] int subs() const { return subs_; }

  /// Team::substitute: player `u` becomes `type`; after time 0 it costs one substitution.
  void substitute(Unum u, int type, Cycle time);

  /// Team::assignPlayerTypes at the first kick-off: recounts on-field and used types, and when
  /// multiple default types are not allowed, gives each player (goalie first, then by number)
  /// whose type is not yet accounted for the lowest type still under pt_max. Returns the changes
  /// (unum, new type) in the order made; the caller substitutes and broadcasts them.
  std::vector<std::pair<Unum, int>> assign_default_types(const PlayerParams& pp, const ServerParams& sp,
                                                         std::optional<Unum> goalie);

 private:
  struct Member {
    bool substituted = false;
    int type = 0;
  };
  std::map<Unum, Member> members_;
  std::map<int, int> on_field_;  ///< rcssserver M_ptype_count
  std::map<int, int> used_;      ///< rcssserver M_ptype_used_count
  int subs_ = 0;
};

/// OnlineCoach::change_player_type checks, in rcssserver's order. nullopt = the substitution is
/// allowed; else the exact reply, e.g. "(warning cannot_sub_while_playon)", "(warning
/// no_subs_left)", "(error out_of_range_player_type)", "(warning no_left_of_that_type)",
/// "(warning no_such_player)", "(warning max_of_that_type_on_field)".
std::optional<std::string> online_substitution_refusal(const TypeBook& book, const PlayerParams& pp,
                                                       const ServerParams& sp, PlayMode mode, Cycle time,
                                                       Unum unum, int type);

/// What a client of side `told` hears of player `id` becoming type `type`
/// (Stadium::substitute): its own side `(change_player_type U T)`, the other `(change_player_type U)`.
std::string change_player_type_message(PlayerId id, int type, Side told);

}  // namespace unison::server
