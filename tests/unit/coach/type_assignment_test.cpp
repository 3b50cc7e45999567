// The type choice as pure functions over the 18 player types a real rcssserver 19 generated
// (fixtures/rcssserver-19/transcripts/coach.txt.gz, what helios-base's coach received).
#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <set>

#include "unison/coach/type_assignment.hpp"
#include "unison/logio/text_file.hpp"
#include "unison/protocol/server_messages.hpp"
#include "unison/sim/closed_form.hpp"

namespace unison {
namespace {

struct Recorded {
  ServerParams sp;
  PlayerParams pp;
  std::vector<PlayerType> types;
  std::map<Unum, int> helios_choice;  // what helios-base's coach sent
};

Recorded recorded() {
  Recorded r;
  auto in =
      logio::LineReader::open(std::string(UNISON_FIXTURES_DIR) + "/rcssserver-19/transcripts/coach.txt.gz");
  if (!in) return r;
  while (auto l = in->next()) {
    const auto close = l->find("] ");
    if (close == std::string_view::npos) continue;
    const std::string_view text = l->substr(close + 2);
    if (l->rfind("C> ", 0) == 0 && text.rfind("(change_player_type ", 0) == 0) {
      int u = 0, t = 0;
      if (std::sscanf(std::string(text).c_str(), "(change_player_type %d %d)", &u, &t) == 2)
        r.helios_choice[u] = t;
      continue;
    }
    if (l->rfind("S> ", 0) != 0) continue;
    auto m = protocol::parse_server_message(text, 18);
    if (!m) continue;
    if (auto* sp = std::get_if<protocol::ServerParamMsg>(&*m)) r.sp = sp->params;
    if (auto* pp = std::get_if<protocol::PlayerParamMsg>(&*m)) r.pp = pp->params;
    if (auto* pt = std::get_if<protocol::PlayerTypeMsg>(&*m)) r.types.push_back(pt->type);
  }
  return r;
}

std::array<RoleDemand, kMaxPlayers> normal_roles() {
  auto f = load_formation(std::string(UNISON_SOURCE_DIR) + "/formations/normal.conf");
  EXPECT_TRUE(f) << f.error().to_string();
  return f ? role_demands(*f) : default_role_demands();
}

TeamTypes all_present() {
  TeamTypes t;
  t.present.fill(true);
  return t;
}

TEST(TypeProfile, FiguresOfTheRecordedTypesFollowTheDashModel) {
  const Recorded r = recorded();
  ASSERT_EQ(r.types.size(), 18u);
  int checked = 0;
  for (const auto& t : r.types) {
    const TypeProfile p = type_profile(t, r.sp);
    EXPECT_EQ(p.id, t.id);
    EXPECT_LE(p.real_speed_max, t.player_speed_max + 1e-12);
    EXPECT_LE(p.sustainable_speed, p.real_speed_max + 1e-12);
    EXPECT_LE(p.top_speed_power, r.sp.max_dash_power + 1e-9);
    // Holding top speed with top_speed_power: one more step of the dash model keeps the speed.
    const double a = p.top_speed_power * t.dash_power_rate * t.effort_max;
    EXPECT_NEAR((p.real_speed_max * t.player_decay + a), p.real_speed_max, 1e-9);
    // The sprint is what core/sim says, and never beyond top speed times the cycles.
    EXPECT_DOUBLE_EQ(p.sprint_distance, sim::player_dash_distance(t, r.sp, TypeProfile::kSprintCycles, 0.0,
                                                                  r.sp.max_dash_power, t.effort_max));
    EXPECT_LE(p.sprint_distance, p.real_speed_max * TypeProfile::kSprintCycles + 1e-9);
    ++checked;
  }
  const TypeProfile p0 = type_profile(r.types[0], r.sp);
  std::printf(
      "checked %d type profiles; type 0: top %.3f m/cycle, %d-cycle sprint %.2f m, held %.3f m/cycle\n",
      checked, p0.real_speed_max, TypeProfile::kSprintCycles, p0.sprint_distance, p0.sustainable_speed);
  EXPECT_NEAR(p0.real_speed_max, 1.0, 1e-9);  // 100 * 0.006 * 1 / (1 - 0.4)
}

TEST(RoleDemands, FromTheNormalFormation) {
  const auto roles = normal_roles();
  std::set<int> priorities;
  for (const auto& r : roles) {
    priorities.insert(r.priority);
    std::printf("role %2d %-15s %-12s wing %d priority %d\n", r.unum, r.name.c_str(),
                std::string(role_need_name(r.need)).c_str(), r.wing, r.priority);
  }
  EXPECT_EQ(priorities.size(), 11u);
  EXPECT_EQ(roles[0].need, RoleNeed::KeepDefault);
  for (Unum u : {9, 10, 11}) EXPECT_EQ(roles[u - 1].need, RoleNeed::Speed) << u;
  for (Unum u : {4, 5}) EXPECT_TRUE(roles[u - 1].wing) << u;  // side backs
  for (Unum u : {4, 5}) EXPECT_EQ(roles[u - 1].need, RoleNeed::Speed) << u;
  EXPECT_EQ(roles[5].need, RoleNeed::Stamina);  // defensive half
  for (Unum u : {2, 3}) EXPECT_EQ(roles[u - 1].need, RoleNeed::Balanced) << u;
  // The centre forward picks first, the goalie last.
  EXPECT_EQ(roles[10].priority, 0);
  EXPECT_EQ(roles[0].priority, 10);
  // The central defenders pick next, before the wing players (helios-base's order): they used to
  // get the slow leftovers.
  for (Unum u : {2, 3}) EXPECT_LE(roles[u - 1].priority, 2) << u;
  const auto table = default_role_demands();
  for (int i = 0; i < kMaxPlayers; ++i) EXPECT_EQ(table[i].type, roles[i].type) << i + 1;
}

TEST(AssignPlayerTypes, BeforeKickOffEveryFieldPlayerGetsAFittingDistinctType) {
  const Recorded r = recorded();
  ASSERT_EQ(r.types.size(), 18u);
  const auto roles = normal_roles();
  const auto rules = substitution_rules(r.pp, r.sp, 0, PlayMode::BeforeKickOff);
  ASSERT_TRUE(rules.allowed);
  EXPECT_FALSE(rules.max_changes);  // free before the first kick-off
  const TeamTypes team = all_present();
  const TypeAssignment a = assign_player_types(r.types, r.sp, roles, rules, team);
  ASSERT_TRUE(check_assignment(a, roles, rules, team, 18))
      << check_assignment(a, roles, rules, team, 18).error().to_string();
  // allow_mult_default_type 0: the server would hand out the lowest free ids to anyone left
  // alone at kick-off, so all eleven are assigned, the goalie type 0 first (as helios-base does).
  ASSERT_EQ(a.changes.size(), 11u);
  EXPECT_EQ(a.changes.front(), (TypeChange{1, 0, 1.0, 1.0}));
  EXPECT_EQ(a.types[0], 0);
  std::set<int> used;
  for (const auto& c : a.changes) {
    if (c.unum != 1) {
      EXPECT_NE(c.type, 0) << c.unum;
    }
    EXPECT_GT(c.gain, 0.0);
    used.insert(c.type);
  }
  EXPECT_EQ(used.size(), a.changes.size());  // pt_max 1

  const TypeScorer s(r.types, r.sp);
  double fw_speed = 0, mf_speed = 0, fw_sta = 0, mf_sta = 0, ours = 0, helios = 0;
  int nfw = 0, nmf = 0;
  for (const auto& role : roles) {
    const int t = a.types[role.unum - 1];
    const auto* p = s.profile(t);
    ASSERT_NE(p, nullptr);
    std::printf(
        "unum %2d %-15s %-9s -> type %2d (helios %2d): top %.3f sprint %.2f m held %.3f inc %.1f extra %.1f "
        "score %.3f\n",
        role.unum, role.name.c_str(), std::string(role_need_name(role.need)).c_str(), t,
        r.helios_choice.count(role.unum) ? r.helios_choice.at(role.unum) : -1, p->real_speed_max,
        p->sprint_distance, p->sustainable_speed, p->stamina_inc_max, p->extra_stamina,
        a.scores[role.unum - 1]);
    ours += a.scores[role.unum - 1];
    if (r.helios_choice.count(role.unum)) helios += s.score(r.helios_choice.at(role.unum), role.need);
    if (role.type == RoleType::Forward) {
      fw_speed += s.speed(t), fw_sta += s.stamina(t), ++nfw;
    } else if (role.need == RoleNeed::Stamina) {
      mf_speed += s.speed(t), mf_sta += s.stamina(t), ++nmf;
    }
  }
  ASSERT_GT(nfw, 0);
  ASSERT_GT(nmf, 0);
  std::printf(
      "forwards: mean speed score %.3f stamina %.3f; central midfielders: speed %.3f stamina %.3f; total "
      "role "
      "score ours %.3f vs helios-base's choice %.3f\n",
      fw_speed / nfw, fw_sta / nfw, mf_speed / nmf, mf_sta / nmf, ours, helios);
  EXPECT_GT(fw_speed / nfw, mf_speed / nmf);
  EXPECT_GT(mf_sta / nmf, fw_sta / nfw);
  // The centre forward (first pick) gets the best speed-role type of all.
  double best = 0;
  for (const auto& t : r.types) best = std::max(best, s.score(t.id, RoleNeed::Speed));
  EXPECT_DOUBLE_EQ(a.scores[10], best);
  // Greedy by our own score beats an assignment made by another criterion, by this score.
  EXPECT_GE(ours, helios);
}

TEST(AssignPlayerTypes, RulesOfTheServerAreKept) {
  const Recorded r = recorded();
  ASSERT_EQ(r.types.size(), 18u);
  const auto roles = normal_roles();
  int cases = 0;

  // play_on: nothing.
  auto rules = substitution_rules(r.pp, r.sp, 1200, PlayMode::PlayOn);
  EXPECT_FALSE(rules.allowed);
  EXPECT_EQ(rules.refusal, "cannot_sub_while_playon");
  auto a = assign_player_types(r.types, r.sp, roles, rules, all_present());
  EXPECT_TRUE(a.changes.empty());
  EXPECT_EQ(a.refusal, "cannot_sub_while_playon");
  ++cases;

  // After the first kick-off, in a stoppage: at most subs_max (3) changes, the largest gains.
  rules = substitution_rules(r.pp, r.sp, 1200, PlayMode::KickInLeft);
  ASSERT_TRUE(rules.allowed);
  ASSERT_TRUE(rules.max_changes);
  EXPECT_EQ(*rules.max_changes, r.pp.subs_max);
  a = assign_player_types(r.types, r.sp, roles, rules, all_present());
  EXPECT_EQ(static_cast<int>(a.changes.size()), r.pp.subs_max);
  EXPECT_TRUE(check_assignment(a, roles, rules, all_present(), 18));
  ++cases;
  // ... and none once they are used up.
  rules = substitution_rules(r.pp, r.sp, 1200, PlayMode::KickInLeft, r.pp.subs_max);
  EXPECT_FALSE(rules.allowed);
  EXPECT_EQ(rules.refusal, "no_subs_left");
  ++cases;
  // A type already used pt_max times after kick-off is not available any more.
  std::vector<int> used(18, 0);
  const auto full = assign_player_types(
      r.types, r.sp, roles, substitution_rules(r.pp, r.sp, 0, PlayMode::BeforeKickOff), all_present());
  used[full.changes.front().type] = 1;
  rules = substitution_rules(r.pp, r.sp, 1200, PlayMode::FreeKickLeft, 0, used);
  a = assign_player_types(r.types, r.sp, roles, rules, all_present());
  for (const auto& c : a.changes) EXPECT_NE(c.type, full.changes.front().type);
  ++cases;
  // Penalty shoot-outs: nothing.
  rules = substitution_rules(r.pp, r.sp, 6000 + 2000, PlayMode::FreeKickLeft);
  EXPECT_FALSE(rules.allowed);
  ++cases;

  // Absent players and players already substituted are not touched; their types stay taken.
  TeamTypes team = all_present();
  team.present[6] = false;         // unum 7 not connected
  team.type[10] = full.types[10];  // the centre forward already has the best speed type
  team.substituted[10] = true;
  rules = substitution_rules(r.pp, r.sp, 0, PlayMode::BeforeKickOff);
  a = assign_player_types(r.types, r.sp, roles, rules, team);
  EXPECT_TRUE(check_assignment(a, roles, rules, team, 18));
  EXPECT_EQ(a.changes.size(), 9u);  // the goalie and 8 field players
  for (const auto& c : a.changes) {
    EXPECT_NE(c.unum, 7);
    EXPECT_NE(c.unum, 11);
    EXPECT_NE(c.type, full.types[10]);
  }
  ++cases;

  // pt_max 2: a type may be given twice; with allow_mult_default_type type 0 is never "full".
  PlayerParams pp2 = r.pp;
  pp2.pt_max = 2;
  rules = substitution_rules(pp2, r.sp, 0, PlayMode::BeforeKickOff);
  a = assign_player_types(r.types, r.sp, roles, rules, all_present());
  EXPECT_TRUE(check_assignment(a, roles, rules, all_present(), 18));
  std::map<int, int> count;
  for (const auto& c : a.changes) ++count[c.type];
  int twice = 0;
  for (const auto& [t, n] : count) {
    EXPECT_LE(n, 2);
    twice += n == 2;
  }
  EXPECT_GT(twice, 0);
  ++cases;

  // The checker catches what the server would refuse.
  TypeAssignment bad = full;
  bad.changes.push_back(TypeChange{1, 5, 0, 0});
  bad.types[0] = 5;
  EXPECT_FALSE(check_assignment(bad, roles, substitution_rules(r.pp, r.sp, 0, PlayMode::BeforeKickOff),
                                all_present(), 18));
  bad = full;
  bad.types[2] = bad.types[3];
  for (auto& c : bad.changes)
    if (c.unum == 3) c.type = bad.types[3];
  EXPECT_FALSE(check_assignment(bad, roles, substitution_rules(r.pp, r.sp, 0, PlayMode::BeforeKickOff),
                                all_present(), 18));
  ++cases;
  std::printf("checked %d rule cases\n", cases);
}

TEST(AssignPlayerTypes, DegenerateTablesDoNotBreakIt) {
  ServerParams sp;
  const auto roles = default_role_demands();
  PlayerParams pp;
  const auto rules = substitution_rules(pp, sp, 0, PlayMode::BeforeKickOff);
  // Only type 0: the goalie gets it; with pt_max 1 nobody else can.
  std::vector<PlayerType> one{PlayerType::default_type(sp)};
  auto a = assign_player_types(one, sp, roles, rules, all_present());
  ASSERT_EQ(a.changes.size(), 1u);
  EXPECT_EQ(a.changes[0].unum, 1);
  EXPECT_TRUE(check_assignment(a, roles, rules, all_present(), 1));
  // Identical types: every figure equal; still one distinct type each, as far as they go.
  std::vector<PlayerType> same(5, PlayerType::default_type(sp));
  for (int i = 0; i < 5; ++i) same[i].id = i;
  a = assign_player_types(same, sp, roles, rules, all_present());
  EXPECT_EQ(a.changes.size(), 5u);
  EXPECT_TRUE(check_assignment(a, roles, rules, all_present(), 5));
  // With allow_mult_default_type identical types are not worth a change.
  PlayerParams mult;
  mult.allow_mult_default_type = true;
  a = assign_player_types(same, sp, roles, substitution_rules(mult, sp, 0, PlayMode::BeforeKickOff),
                          all_present());
  EXPECT_TRUE(a.changes.empty());
  // No types at all.
  a = assign_player_types(std::span<const PlayerType>{}, sp, roles, rules, all_present());
  EXPECT_TRUE(check_assignment(a, roles, rules, all_present(), 0));
  for (const auto& c : a.changes) EXPECT_EQ(c.type, 0);
}

}  // namespace
}  // namespace unison
