#include "unison/coach/type_assignment.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "unison/sim/closed_form.hpp"

namespace unison {

TypeProfile type_profile(const PlayerType& t, const ServerParams& sp) {
  TypeProfile p;
  p.id = t.id;
  const double accel_per_power = t.dash_power_rate * t.effort_max;  // [m/cycle^2 per power unit]
  p.real_speed_max = t.real_speed_max(sp.max_dash_power);
  p.first_dash_speed = std::min(sp.max_dash_power * accel_per_power, t.player_speed_max);
  // rcssserver's dash: v += power * dpr * effort (capped), x += v, v *= decay; core/sim has it.
  p.sprint_distance =
      sim::player_dash_distance(t, sp, TypeProfile::kSprintCycles, 0.0, sp.max_dash_power, t.effort_max);
  // Steady state v = a / (1 - decay): the power that holds the top speed.
  p.top_speed_power =
      accel_per_power > 0.0 ? p.real_speed_max * (1.0 - t.player_decay) / accel_per_power : 0.0;
  p.stamina_drain = std::max(0.0, p.top_speed_power - t.stamina_inc_max);
  p.sustainable_speed = std::min(p.real_speed_max, std::min(t.stamina_inc_max, sp.max_dash_power) *
                                                       accel_per_power / (1.0 - t.player_decay));
  p.stamina_inc_max = t.stamina_inc_max;
  p.extra_stamina = t.extra_stamina;
  p.kickable_area = t.kickable_area(sp.ball_size);
  p.kick_rand = t.kick_rand;
  p.kick_power_rate = t.kick_power_rate;
  return p;
}

std::string_view role_need_name(RoleNeed n) {
  switch (n) {
    case RoleNeed::KeepDefault: return "keep-default";
    case RoleNeed::Speed: return "speed";
    case RoleNeed::Stamina: return "stamina";
    case RoleNeed::Balanced: return "balanced";
  }
  return "?";
}

namespace {

RoleNeed need_of(RoleType type, bool wing) {
  switch (type) {
    case RoleType::Goalie: return RoleNeed::KeepDefault;
    case RoleType::Forward: return RoleNeed::Speed;
    case RoleType::Midfielder: return wing ? RoleNeed::Speed : RoleNeed::Stamina;
    case RoleType::Defender: return wing ? RoleNeed::Speed : RoleNeed::Balanced;
  }
  return RoleNeed::Balanced;
}

// Groups in picking order, as helios-base's sample coach picks: the centre forward, the central
// defenders (a slow centre back is what a fast forward beats), then the wing players (side forwards
// and side backs), then the central midfielders, who need stamina more than speed.
int group_of(const RoleDemand& r) {
  if (r.type == RoleType::Goalie) return 9;
  if (r.wing) return 2;
  if (r.type == RoleType::Forward) return 0;
  if (r.type == RoleType::Defender) return 1;
  return 3;
}

void set_priorities(std::array<RoleDemand, kMaxPlayers>& roles,
                    const std::array<double, kMaxPlayers>& abs_y) {
  std::array<int, kMaxPlayers> order{};
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) {
    const int ga = group_of(roles[a]), gb = group_of(roles[b]);
    if (ga != gb) return ga < gb;
    // Among the wing players the side forwards first, then the side backs, then the midfielders.
    const auto line = [](RoleType t) { return t == RoleType::Forward ? 0 : t == RoleType::Defender ? 1 : 2; };
    if (line(roles[a].type) != line(roles[b].type)) return line(roles[a].type) < line(roles[b].type);
    // Inside a group the most central first (the centre forward before the side forwards).
    if (std::abs(abs_y[a] - abs_y[b]) > 1e-6) return abs_y[a] < abs_y[b];
    return roles[a].unum < roles[b].unum;
  });
  for (int rank = 0; rank < kMaxPlayers; ++rank) roles[order[rank]].priority = rank;
}

}  // namespace

std::array<RoleDemand, kMaxPlayers> role_demands(const Formation& f) {
  std::array<RoleDemand, kMaxPlayers> out{};
  const auto homes = f.home_positions(Vec2{0.0, 0.0});
  std::array<double, kMaxPlayers> abs_y{};
  for (int i = 0; i < kMaxPlayers; ++i) {
    const Role& r = f.roles()[i];
    RoleDemand& d = out[i];
    d.unum = i + 1;
    d.name = r.name;
    d.type = r.type;
    abs_y[i] = std::abs(homes[i].y);
    d.wing = r.type != RoleType::Goalie && abs_y[i] >= RoleDemand::kWingY;
    d.need = need_of(d.type, d.wing);
  }
  set_priorities(out, abs_y);
  return out;
}

std::array<RoleDemand, kMaxPlayers> default_role_demands() {
  struct Row {
    const char* name;
    RoleType type;
    double abs_y;  // [m] typical lateral position of the role in helios-base's 4-3-3
  };
  static constexpr std::array<Row, kMaxPlayers> kTable{{
      {"Goalie", RoleType::Goalie, 0.0},
      {"CenterBackL", RoleType::Defender, 5.0},
      {"CenterBackR", RoleType::Defender, 5.0},
      {"SideBackL", RoleType::Defender, 20.0},
      {"SideBackR", RoleType::Defender, 20.0},
      {"DefensiveHalf", RoleType::Midfielder, 0.0},
      {"OffensiveHalfL", RoleType::Midfielder, 9.0},
      {"OffensiveHalfR", RoleType::Midfielder, 9.0},
      {"SideForwardL", RoleType::Forward, 15.0},
      {"SideForwardR", RoleType::Forward, 15.0},
      {"CenterForward", RoleType::Forward, 0.0},
  }};
  std::array<RoleDemand, kMaxPlayers> out{};
  std::array<double, kMaxPlayers> abs_y{};
  for (int i = 0; i < kMaxPlayers; ++i) {
    out[i].unum = i + 1;
    out[i].name = kTable[i].name;
    out[i].type = kTable[i].type;
    abs_y[i] = kTable[i].abs_y;
    out[i].wing = kTable[i].type != RoleType::Goalie && abs_y[i] >= RoleDemand::kWingY;
    out[i].need = need_of(out[i].type, out[i].wing);
  }
  set_priorities(out, abs_y);
  return out;
}

// ---------------------------------------------------------------- scoring

namespace {
// Min-max normalisation to [0, 1]; a figure that does not vary scores 0.5 for every type.
std::vector<double> normalised(const std::vector<double>& v, bool larger_is_better) {
  std::vector<double> out(v.size(), 0.5);
  if (v.empty()) return out;
  const auto [lo, hi] = std::minmax_element(v.begin(), v.end());
  const double range = *hi - *lo;
  if (range < 1e-12) return out;
  for (std::size_t i = 0; i < v.size(); ++i) {
    const double x = (v[i] - *lo) / range;
    out[i] = larger_is_better ? x : 1.0 - x;
  }
  return out;
}
template <typename F>
std::vector<double> figure(const std::vector<TypeProfile>& ps, F f) {
  std::vector<double> v;
  v.reserve(ps.size());
  for (const auto& p : ps) v.push_back(f(p));
  return v;
}
}  // namespace

TypeScorer::TypeScorer(std::span<const PlayerType> types, const ServerParams& sp) {
  profiles_.reserve(types.size());
  for (const auto& t : types) profiles_.push_back(type_profile(t, sp));
  const auto sprint = normalised(figure(profiles_, [](const auto& p) { return p.sprint_distance; }), true);
  const auto top = normalised(figure(profiles_, [](const auto& p) { return p.real_speed_max; }), true);
  const auto accel = normalised(figure(profiles_, [](const auto& p) { return p.first_dash_speed; }), true);
  const auto sustain = normalised(figure(profiles_, [](const auto& p) { return p.sustainable_speed; }), true);
  const auto drain = normalised(figure(profiles_, [](const auto& p) { return p.stamina_drain; }), false);
  const auto inc = normalised(figure(profiles_, [](const auto& p) { return p.stamina_inc_max; }), true);
  const auto extra = normalised(figure(profiles_, [](const auto& p) { return p.extra_stamina; }), true);
  const auto kpr = normalised(figure(profiles_, [](const auto& p) { return p.kick_power_rate; }), true);
  const auto area = normalised(figure(profiles_, [](const auto& p) { return p.kickable_area; }), true);
  const auto krand = normalised(figure(profiles_, [](const auto& p) { return p.kick_rand; }), false);
  const std::size_t n = profiles_.size();
  speed_.resize(n);
  stamina_.resize(n);
  kick_.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    // Speed: mostly how far a sprint gets (top speed and acceleration together), then top speed.
    speed_[i] = 0.5 * sprint[i] + 0.3 * top[i] + 0.2 * accel[i];
    // Stamina: the speed held forever, the loss at top speed, recovery, the reserve.
    stamina_[i] = 0.35 * sustain[i] + 0.25 * drain[i] + 0.2 * inc[i] + 0.2 * extra[i];
    kick_[i] = 0.5 * kpr[i] + 0.3 * area[i] + 0.2 * krand[i];
  }
}

std::optional<std::size_t> TypeScorer::index(int type_id) const {
  for (std::size_t i = 0; i < profiles_.size(); ++i)
    if (profiles_[i].id == type_id) return i;
  return std::nullopt;
}

const TypeProfile* TypeScorer::profile(int type_id) const {
  const auto i = index(type_id);
  return i ? &profiles_[*i] : nullptr;
}
double TypeScorer::speed(int type_id) const {
  const auto i = index(type_id);
  return i ? speed_[*i] : 0.0;
}
double TypeScorer::stamina(int type_id) const {
  const auto i = index(type_id);
  return i ? stamina_[*i] : 0.0;
}
double TypeScorer::kick(int type_id) const {
  const auto i = index(type_id);
  return i ? kick_[*i] : 0.0;
}

double TypeScorer::score(int type_id, RoleNeed need) const {
  const auto i = index(type_id);
  if (!i) return 0.0;
  switch (need) {
    case RoleNeed::KeepDefault: return type_id == 0 ? 1.0 : 0.0;
    // A forward/wing who is fast but exhausted after a few sprints is no use either.
    case RoleNeed::Speed: return 0.6 * speed_[*i] + 0.25 * stamina_[*i] + 0.15 * kick_[*i];
    case RoleNeed::Stamina: return 0.7 * stamina_[*i] + 0.3 * speed_[*i];
    case RoleNeed::Balanced: return 0.5 * speed_[*i] + 0.5 * stamina_[*i];
  }
  return 0.0;
}

// ---------------------------------------------------------------- rules and assignment

SubstitutionRules substitution_rules(const PlayerParams& pp, const ServerParams& sp, Cycle time,
                                     PlayMode mode, int subs_done, std::vector<int> used_count) {
  SubstitutionRules r;
  r.pt_max = pp.pt_max;
  r.allow_mult_default_type = pp.allow_mult_default_type;
  r.used_count = std::move(used_count);
  r.used_count.resize(static_cast<std::size_t>(std::max(pp.player_types, 0)), 0);
  if (mode == PlayMode::PlayOn) {
    r.allowed = false;
    r.refusal = "cannot_sub_while_playon";
    return r;
  }
  if (sp.half_time >= 0 &&
      time >= sp.half_time_cycles() * sp.nr_normal_halfs + sp.extra_half_time_cycles() * sp.nr_extra_halfs) {
    r.allowed = false;
    r.refusal = "cannot_sub_while_penalty_shootouts";
    return r;
  }
  if (time > 0) {  // Team::substitute counts only after the first kick-off
    r.max_changes = std::max(0, pp.subs_max - subs_done);
    if (*r.max_changes == 0) {
      r.allowed = false;
      r.refusal = "no_subs_left";
    }
  }
  return r;
}

namespace {
// How many more players may be changed to type t (rcssserver's ptypeCount/ptypeUsedCount checks).
int capacity(int t, const SubstitutionRules& rules, const std::array<int, kMaxPlayers>& types,
             const std::array<bool, kMaxPlayers>& substituted, bool after_kick_off) {
  if (t == 0 && rules.allow_mult_default_type) return kMaxPlayers;
  int on_field = 0;
  for (int i = 0; i < kMaxPlayers; ++i)
    if (types[i] == t && (t != 0 || substituted[i]))
      ++on_field;  // unsubstituted players are not counted for 0
  int cap = rules.pt_max - on_field;
  if (after_kick_off && static_cast<std::size_t>(t) < rules.used_count.size())
    cap = std::min(cap, rules.pt_max - rules.used_count[t]);
  return cap;
}
}  // namespace

TypeAssignment assign_player_types(std::span<const PlayerType> types, const ServerParams& sp,
                                   std::span<const RoleDemand> roles, const SubstitutionRules& rules,
                                   const TeamTypes& team) {
  TypeAssignment a;
  a.types = team.type;
  const TypeScorer scorer(types, sp);
  for (const auto& r : roles)
    if (r.unum >= 1 && r.unum <= kMaxPlayers)
      a.scores[r.unum - 1] = scorer.score(team.type[r.unum - 1], r.need);
  if (!rules.allowed) {
    a.refusal = rules.refusal;
    return a;
  }
  // Without allow_mult_default_type, rcssserver's kick-off (Team::assignPlayerTypes) gives every
  // player nobody substituted the lowest type id still below pt_max, the goalie first: leaving a
  // player alone means an arbitrary type, so every present player is assigned explicitly, the
  // goalie type 0 (as helios-base's coach does).
  const bool must_assign = !rules.allow_mult_default_type;
  std::vector<const RoleDemand*> order;
  for (const auto& r : roles) order.push_back(&r);
  std::stable_sort(order.begin(), order.end(), [](const auto* x, const auto* y) {
    const bool gx = x->need == RoleNeed::KeepDefault, gy = y->need == RoleNeed::KeepDefault;
    if (gx != gy) return gx;  // the goalie claims type 0 first
    return x->priority < y->priority;
  });

  std::array<bool, kMaxPlayers> substituted = team.substituted;
  const bool after_kick_off = rules.max_changes.has_value();
  for (const RoleDemand* r : order) {
    if (r->unum < 1 || r->unum > kMaxPlayers) continue;
    const int i = r->unum - 1;
    if (!team.present[i] || team.substituted[i]) continue;
    if (r->need == RoleNeed::KeepDefault) {
      if ((must_assign || a.types[i] != 0) && scorer.profile(0) &&
          capacity(0, rules, a.types, substituted, after_kick_off) > 0) {
        a.changes.push_back(TypeChange{r->unum, 0, 1.0, 1.0 - (must_assign ? 0.0 : a.scores[i])});
        a.types[i] = 0;
        substituted[i] = true;
        a.scores[i] = 1.0;
      }
      continue;
    }
    // An unsubstituted player of a must-assign team has no type worth keeping (see above).
    const double current = must_assign ? -1.0 : scorer.score(a.types[i], r->need);
    int best = -1;
    double best_score = current + 1e-9;
    for (const auto& p : scorer.profiles()) {
      if (p.id < 0) continue;
      if (!must_assign && p.id == a.types[i]) continue;  // already of this type: nothing to change
      if (capacity(p.id, rules, a.types, substituted, after_kick_off) <= 0) continue;
      const double s = scorer.score(p.id, r->need);
      if (s > best_score) {
        best_score = s;
        best = p.id;
      }
    }
    if (best < 0) continue;
    a.changes.push_back(TypeChange{r->unum, best, best_score, best_score - std::max(current, 0.0)});
    a.types[i] = best;
    substituted[i] = true;
    a.scores[i] = best_score;
  }
  if (rules.max_changes && static_cast<int>(a.changes.size()) > *rules.max_changes) {
    // Keep the changes that gain most, in their order; undo the others.
    std::vector<TypeChange> by_gain = a.changes;
    std::stable_sort(by_gain.begin(), by_gain.end(),
                     [](const auto& x, const auto& y) { return x.gain > y.gain; });
    by_gain.resize(static_cast<std::size_t>(*rules.max_changes));
    std::vector<TypeChange> kept;
    for (const auto& c : a.changes) {
      const bool keep =
          std::any_of(by_gain.begin(), by_gain.end(), [&](const auto& k) { return k.unum == c.unum; });
      if (keep) {
        kept.push_back(c);
      } else {
        a.types[c.unum - 1] = team.type[c.unum - 1];
        for (const auto& r : roles)
          if (r.unum == c.unum) a.scores[c.unum - 1] = scorer.score(team.type[c.unum - 1], r.need);
      }
    }
    a.changes = std::move(kept);
  }
  return a;
}

Expected<void> check_assignment(const TypeAssignment& a, std::span<const RoleDemand> roles,
                                const SubstitutionRules& rules, const TeamTypes& team, int player_types) {
  if (!rules.allowed && !a.changes.empty())
    return unexpected("changes planned although the rules allow none (" + rules.refusal + ")");
  if (rules.max_changes && static_cast<int>(a.changes.size()) > *rules.max_changes)
    return unexpected(std::to_string(a.changes.size()) + " changes but only " +
                      std::to_string(*rules.max_changes) + " substitutions left");
  std::array<bool, kMaxPlayers> substituted = team.substituted;
  for (const auto& c : a.changes) {
    const std::string who = "unum " + std::to_string(c.unum);
    if (c.unum < 1 || c.unum > kMaxPlayers) return unexpected("no such player", who);
    if (c.type < 0 || c.type >= player_types)
      return unexpected("type " + std::to_string(c.type) + " out of range", who);
    if (!team.present[c.unum - 1]) return unexpected("player not connected", who);
    for (const auto& r : roles)
      if (r.unum == c.unum && r.need == RoleNeed::KeepDefault && c.type != 0)
        return unexpected("the goalie must keep type 0", who);
    if (a.types[c.unum - 1] != c.type) return unexpected("result table disagrees with the change", who);
    substituted[c.unum - 1] = true;
  }
  for (int t = 0; t < player_types; ++t) {
    if (t == 0 && rules.allow_mult_default_type) continue;
    int n = 0;
    for (int i = 0; i < kMaxPlayers; ++i)
      if (a.types[i] == t && (t != 0 || substituted[i])) ++n;
    if (n > rules.pt_max)
      return unexpected(std::to_string(n) + " players of type " + std::to_string(t) + " (pt_max " +
                        std::to_string(rules.pt_max) + ")");
  }
  return {};
}

}  // namespace unison
