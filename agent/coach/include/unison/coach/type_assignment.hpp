#pragma once
// Heterogeneous player types for the roles of a formation (pure functions, no I/O).
//
// What librcsc/helios-base's sample coach does conceptually, made explicit: every type gets a
// profile of physical figures (computed with core/sim, not guessed), every role a demand (which
// figures matter for it), every (role, type) pair a score in [0, 1], and the roles pick their best
// still-available type greedily in priority order (helios-base substitutes its centre forward
// first, then the others, each time taking the fastest type left).
//
// Demands (issue 4): speed (top speed, acceleration, kick power) for forwards and wing players,
// stamina (recovery per cycle, extra stamina, the speed held without losing stamina) for
// midfielders, balanced for central defenders, and the goalie keeps type 0.
//
// Substitution rules reproduced from rcssserver 19 (coach.cpp OnlineCoach::change_player_type,
// team.cpp Team::substitute):
//  * no substitution in play_on (warning cannot_sub_while_playon);
//  * at most pt_max players of one type on the field (warning max_of_that_type_on_field);
//    type 0 is unlimited only with allow_mult_default_type; without it, at the first kick-off
//    the server itself gives each player nobody substituted the lowest type id with room left
//    (goalie first), so all eleven end up with distinct types anyway (Team::assignPlayerTypes);
//  * substitutions made while the clock is still 0 (before the first kick-off) are free; after
//    it each counts against subs_max (warning no_subs_left) and against the type's use count
//    (warning no_left_of_that_type once pt_max players were changed to it);
//  * the singular command may change the goalie in rcssserver 19, the plural change_player_types
//    refuses it (cannot_change_goalie); we never change the goalie.

#include <array>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "unison/base/expected.hpp"
#include "unison/base/ids.hpp"
#include "unison/formation/formation.hpp"
#include "unison/model/params.hpp"
#include "unison/model/play_mode.hpp"

namespace unison {

/// Physical figures of one player type, derived from its (player_type ...) and the server params.
struct TypeProfile {
  int id = 0;
  double real_speed_max = 0.0;    ///< [m/cycle] top speed dashing at max power with effort_max
  double first_dash_speed = 0.0;  ///< [m/cycle] speed after one max-power dash from rest (acceleration)
  double sprint_distance = 0.0;   ///< [m] distance covered in kSprintCycles dashing from rest (core/sim)
  double top_speed_power = 0.0;   ///< dash power needed to hold real_speed_max
  double stamina_drain = 0.0;  ///< [stamina/cycle] net loss holding top speed (power - stamina_inc_max, >= 0)
  double sustainable_speed = 0.0;  ///< [m/cycle] fastest speed held with dash power <= stamina_inc_max
  double stamina_inc_max = 0.0;    ///< [stamina/cycle] recovery per cycle
  double extra_stamina = 0.0;      ///< stamina available when the normal stamina is exhausted
  double kickable_area = 0.0;      ///< [m] player_size + kickable_margin + ball_size
  double kick_rand = 0.0;          ///< kick noise factor (smaller is better)
  double kick_power_rate = 0.0;    ///< ball acceleration per kick power
  static constexpr int kSprintCycles = 20;
};

TypeProfile type_profile(const PlayerType& t, const ServerParams& sp);

/// What a role needs from its player type.
enum class RoleNeed { KeepDefault, Speed, Stamina, Balanced };
std::string_view role_need_name(RoleNeed n);

struct RoleDemand {
  Unum unum = 0;
  std::string name{};
  RoleType type = RoleType::Midfielder;
  bool wing = false;  ///< plays on a touch line side (|home y| >= kWingY at the centre ball)
  RoleNeed need = RoleNeed::Balanced;
  int priority = 0;                       ///< lower picks first
  static constexpr double kWingY = 12.0;  ///< [m]
};

/// The demands of the 11 roles of a formation (use the normal-play one): the role type from the
/// file, wing from the home position with the ball at the centre spot; priority: forwards (the
/// most central first), then wing players, then central midfielders, then central defenders.
std::array<RoleDemand, kMaxPlayers> role_demands(const Formation& f);
/// The same from helios-base's 4-3-3 numbering (1 goalie, 2-3 centre backs, 4-5 side backs,
/// 6 defensive half, 7-8 offensive halves, 9-10 side forwards, 11 centre forward), for when no
/// formation file is at hand.
std::array<RoleDemand, kMaxPlayers> default_role_demands();

/// Score in [0, 1] of each type for each need, the figures min-max normalised over `types`
/// (so the scale of the server's parameters does not matter).
class TypeScorer {
 public:
  TypeScorer(std::span<const PlayerType> types, const ServerParams& sp);
  [[nodiscard]] double score(int type_id, RoleNeed need) const;
  [[nodiscard]] double speed(int type_id) const;
  [[nodiscard]] double stamina(int type_id) const;
  [[nodiscard]] double kick(int type_id) const;
  [[nodiscard]] const std::vector<TypeProfile>& profiles() const { return profiles_; }
  [[nodiscard]] const TypeProfile* profile(int type_id) const;

 private:
  [[nodiscard]] std::optional<std::size_t> index(int type_id) const;
  std::vector<TypeProfile> profiles_;
  std::vector<double> speed_, stamina_, kick_;
};

/// The substitution rules in force, from the player params, the clock and the play mode.
struct SubstitutionRules {
  bool allowed = true;    ///< false in play_on (or in penalty shoot-outs)
  std::string refusal{};  ///< why not allowed (the server's warning)
  int pt_max = 1;
  bool allow_mult_default_type = false;
  std::optional<int> max_changes{};  ///< nullopt: unlimited (clock still 0)
  std::vector<int> used_count{};     ///< per type id: substitutions to it after the first kick-off
};

/// `subs_done`/`used_count`: what this team already did after the first kick-off.
SubstitutionRules substitution_rules(const PlayerParams& pp, const ServerParams& sp, Cycle time,
                                     PlayMode mode, int subs_done = 0, std::vector<int> used_count = {});

struct TypeChange {
  Unum unum = 0;
  int type = 0;
  double score = 0.0;  ///< of the new type for the role
  double gain = 0.0;   ///< score minus that of the current type
  friend bool operator==(const TypeChange&, const TypeChange&) = default;
};

/// Current state of the team's players (index unum-1).
struct TeamTypes {
  std::array<int, kMaxPlayers> type{};          ///< current type id (0 = default)
  std::array<bool, kMaxPlayers> substituted{};  ///< changed by a command already (keeps its type)
  std::array<bool, kMaxPlayers> present{};      ///< connected (only these can be changed)
};

struct TypeAssignment {
  std::vector<TypeChange> changes;           ///< in priority order; send one command each
  std::array<int, kMaxPlayers> types{};      ///< the team's types after the changes
  std::array<double, kMaxPlayers> scores{};  ///< each role's score with its type
  std::string refusal{};                     ///< non-empty when the rules allow no change
};

/// Greedy assignment: the goalie (KeepDefault) claims type 0, then the roles by priority each take
/// the best type still available under the rules (a type's capacity is pt_max minus the players
/// already of it). Without allow_mult_default_type every present, unsubstituted player gets a
/// type, because rcssserver's kick-off (Team::assignPlayerTypes) would otherwise hand it the
/// lowest free type id; with it, a player stays at type 0 unless a type scores better. Players
/// already substituted and absent players are not changed. With max_changes the changes of
/// largest gain are kept.
TypeAssignment assign_player_types(std::span<const PlayerType> types, const ServerParams& sp,
                                   std::span<const RoleDemand> roles, const SubstitutionRules& rules,
                                   const TeamTypes& team);

/// Checks a plan against the rules (for tests and as a guard before sending): the error names the
/// offending unum/type.
Expected<void> check_assignment(const TypeAssignment& a, std::span<const RoleDemand> roles,
                                const SubstitutionRules& rules, const TeamTypes& team, int player_types);

}  // namespace unison
