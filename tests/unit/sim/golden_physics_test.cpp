// core/sim with noise off replays the real rcssserver 19 physics traces
// (tests/fixtures/rcssserver-19/golden/physics) cycle by cycle.
//
// For every scenario: start from the server's fullstate of the cycle before the scenario, apply
// the trainer placements and mode changes, apply each player datagram's commands through core/sim
// in datagram order (the server parses them as they arrive), and at the trainer's (done) run one
// step; then compare the world with every (fullstate ...) the players receive for that cycle:
// ball and player positions and velocities, body and neck angles, stamina/effort/recovery/capacity,
// the "k" (kicked) and "t" (tackling) markers and the receiving player's command counts.
//
// Tolerance: the server prints doubles with 6 significant digits, so a printed value p stands for
// a true value within half a unit of its 6th digit, which is at most 5e-6 * |p|. core/sim does
// the same double arithmetic in the same order, so its error is only that rounding; we accept
// |ours - p| <= 5e-6 * |p| + 1e-6 (the absolute 1e-6 floor covers printed values that are
// rounding residues of zero, e.g. 9.51223e-17 or -1.73219e-60; it is 100x tighter than a 6-digit
// print of any quantity of order 0.1). Angles are compared modulo 360 deg with the same rule.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <set>
#include <string>

#include "unison/sim/world.hpp"
#include "unison/test_support/fixture_trace.hpp"
#include "unison/test_support/golden_scenario.hpp"

namespace {

using namespace unison;
using namespace unison::test_support;
using protocol::Fullstate;
using protocol::FullstatePlayer;

const std::string kDir = std::string(UNISON_FIXTURES_DIR) + "/rcssserver-19/golden/physics";

// Scenarios that cannot be reproduced exactly, with the reason. Each is still replayed and its
// mismatches are printed; it only does not fail the test.
const std::map<std::string, std::string> kKnownMismatch = {};

struct Mismatch {
  int line;
  std::string what;
  double expected;
  double got;
};

bool close(double expected, double got) {
  return std::fabs(got - expected) <= 5e-6 * std::fabs(expected) + 1e-6;
}
bool close_deg(double expected, double got) {
  double d = std::fmod(got - expected, 360.0);
  if (d > 180.0) d -= 360.0;
  if (d < -180.0) d += 360.0;
  return std::fabs(d) <= 5e-6 * std::fabs(expected) + 1e-6;
}

struct ScenarioResult {
  std::string name;
  int cycles = 0;       // steps compared
  int comparisons = 0;  // fullstate messages compared
  int values = 0;       // numbers compared
  int referee_modes = 0;
  int referee_placements = 0;
  std::vector<Mismatch> mismatches;
  std::string error;
};

std::optional<std::size_t> client_index(const sim::WorldState& w, const std::string& client) {
  const auto id = client_player(client);
  if (!id) return std::nullopt;
  return w.index_of(*id);
}

std::string player_name(const FullstatePlayer& f) {
  return std::string(1, f.side == Side::Left ? 'l' : 'r') + std::to_string(f.unum);
}

ScenarioResult replay(const std::string& path) {
  ScenarioResult res;
  auto tr = read_golden_scenario(path);
  if (!tr) {
    res.name = path;
    res.error = tr.error().to_string();
    return res;
  }
  res.name = tr->name;
  const ServerParams& sp = tr->sp;
  std::vector<PlayerType> types{tr->type0};
  const sim::SimParams prm{sp, types};
  ZeroNoiseRng rng;

  // The state of the cycle before the scenario.
  sim::WorldState w;
  const Fullstate& init = tr->initial.front();
  w.time = init.time;
  w.mode = play_mode_from_string(init.play_mode).value_or(PlayMode::BeforeKickOff);
  w.ball.pos = {init.ball_x, init.ball_y};
  w.ball.vel = {init.ball_vx, init.ball_vy};
  for (const FullstatePlayer& f : init.players) {
    PlayerState p;
    p.id = {f.side, f.unum};
    p.goalie = f.goalie;
    p.type_id = f.type;
    p.pos = {f.x, f.y};
    p.vel = {f.vx, f.vy};
    p.body = Angle::rad(f.body * sim::kDeg2Rad);
    p.neck = Angle::rad(f.neck * sim::kDeg2Rad);
    p.stamina = f.stamina;
    p.effort = f.effort;
    p.recovery = f.recovery;
    p.capacity = f.capacity.value_or(0.0);
    w.players.push_back(p);
  }

  std::set<std::string> compared_clients;
  bool stepped = false;
  auto fail = [&](int line, std::string what, double e, double g) {
    res.mismatches.push_back({line, std::move(what), e, g});
  };

  for (const ScenarioEvent& e : tr->events) {
    switch (e.kind) {
      case ScenarioEvent::Kind::Trainer:
        if (const auto* mv = std::get_if<protocol::TrainerMove>(&e.trainer)) {
          // (move (ball) X Y [DIR [VX VY]]) / (move (player TEAM UNUM) X Y [BODY [VX VY]])
          std::optional<Vec2> vel;
          if (mv->vx && mv->vy) vel = Vec2{*mv->vx, *mv->vy};
          if (mv->ball) {
            sim::place_ball(w, {mv->x, mv->y}, vel.value_or(Vec2{}));
            break;
          }
          const Side side = mv->team == "GoldR" ? Side::Right : Side::Left;
          auto idx = w.index_of(PlayerId{side, mv->unum});
          if (!idx) break;
          std::optional<Angle> body;
          if (mv->dir) body = Angle::rad(std::clamp(*mv->dir, sp.minmoment, sp.maxmoment) * sim::kDeg2Rad);
          sim::place_player(w, *idx, {mv->x, mv->y}, body, vel, prm, rng);
        } else if (const auto* cm = std::get_if<protocol::ChangeMode>(&e.trainer)) {
          if (auto m = play_mode_from_string(cm->mode)) w.mode = *m;
        } else if (std::holds_alternative<protocol::Done>(e.trainer)) {
          sim::advance(w, prm, rng);
          stepped = true;
          ++res.cycles;
          compared_clients.clear();
        }
        break;  // eye / ear / ... do not change the world
      case ScenarioEvent::Kind::PlayerDatagram: {
        auto idx = client_index(w, e.client);
        if (!idx) break;
        for (const protocol::PlayerCommand& c : e.commands) {
          if (const auto* neck = std::get_if<TurnNeck>(&c)) {
            sim::apply_command(w, *idx, *neck, prm);
            continue;
          }
          const std::optional<BodyCommand> body = protocol::body_command(c);
          if (!body) continue;  // say, change_view, done, ...: no physics
          const sim::CommandOutcome out = sim::apply_command(w, *idx, *body, prm, rng);
          if (tr->referee) {
            // Referee stand-in (the referee is the server's, not core/sim's): a goalie's catch
            // gives its side a free kick with the ball held (Referee::ballCaught ->
            // Stadium::ballCaught sets the catcher); a kick of the held ball restarts play.
            if (out.catch_ && out.catch_->caught) {
              w.mode = sided(PlayMode::FreeKickLeft, w.players[*idx].id.side);
              w.ball_catcher = *idx;
            }
          }
        }
        break;
      }
      case ScenarioEvent::Kind::Fullstate: {
        if (!stepped || compared_clients.count(e.client)) break;
        compared_clients.insert(e.client);
        ++res.comparisons;
        const Fullstate& fs = e.fullstate;
        const int ln = e.line;
        auto cmp = [&](const std::string& what, double expected, double got) {
          ++res.values;
          if (!close(expected, got)) fail(ln, what, expected, got);
        };
        auto cmp_deg = [&](const std::string& what, double expected, double got) {
          ++res.values;
          if (!close_deg(expected, got)) fail(ln, what, expected, got);
        };
        // Play mode: the referee (only in the *_referee scenarios) changes it during the step;
        // the replay adopts the server's mode there.
        const auto mode = play_mode_from_string(fs.play_mode);
        if (mode && *mode != w.mode) {
          if (tr->referee) {
            w.mode = *mode;
            ++res.referee_modes;
          } else if (!fs.play_mode.starts_with("goalie_catch_ball")) {
            fail(ln, "pmode " + fs.play_mode + " vs " + std::string(to_string(w.mode)), 0, 1);
          }
        }
        if (tr->referee && w.mode == PlayMode::BeforeKickOff) {
          // Referee stand-in: before kick-off the referee moves a player found in the opponent
          // half to a RANDOM spot of its own half (Referee::placePlayersInTheirField, drawn
          // from the server's time-seeded RNG, so not reproducible): adopt the server's spot.
          for (const FullstatePlayer& f : fs.players) {
            auto idx = w.index_of(PlayerId{f.side, f.unum});
            if (!idx) continue;
            PlayerState& p = w.players[*idx];
            const bool wrong_half = p.id.side == Side::Left ? p.pos.x > 0 : p.pos.x < 0;
            if (wrong_half) {
              p.pos = {f.x, f.y};
              ++res.referee_placements;
            }
          }
        }
        cmp("ball.x", fs.ball_x, w.ball.pos.x);
        cmp("ball.y", fs.ball_y, w.ball.pos.y);
        cmp("ball.vx", fs.ball_vx, w.ball.vel.x);
        cmp("ball.vy", fs.ball_vy, w.ball.vel.y);
        for (const FullstatePlayer& f : fs.players) {
          auto idx = w.index_of(PlayerId{f.side, f.unum});
          const std::string who = player_name(f) + ".";
          if (!idx) {
            fail(ln, who + "missing", 0, 0);
            continue;
          }
          const PlayerState& p = w.players[*idx];
          cmp(who + "x", f.x, p.pos.x);
          cmp(who + "y", f.y, p.pos.y);
          cmp(who + "vx", f.vx, p.vel.x);
          cmp(who + "vy", f.vy, p.vel.y);
          cmp_deg(who + "body", f.body, p.body.deg());
          cmp_deg(who + "neck", f.neck, p.neck.deg());
          cmp(who + "stamina", f.stamina, p.stamina);
          cmp(who + "effort", f.effort, p.effort);
          cmp(who + "recovery", f.recovery, p.recovery);
          cmp(who + "capacity", f.capacity.value_or(0.0), p.capacity);
          cmp(who + "flag_k", f.kick ? 1 : 0, p.last.kicked ? 1 : 0);
          cmp(who + "flag_t", f.tackle ? 1 : 0, p.tackle_cycles > 0 ? 1 : 0);
          if (e.client == player_name(f) && fs.counts.size() >= 6) {
            cmp(who + "count.kick", fs.counts[0], p.counts.kick);
            cmp(who + "count.dash", fs.counts[1], p.counts.dash);
            cmp(who + "count.turn", fs.counts[2], p.counts.turn);
            cmp(who + "count.catch", fs.counts[3], p.counts.catch_);
            cmp(who + "count.move", fs.counts[4], p.counts.move);
            cmp(who + "count.turn_neck", fs.counts[5], p.counts.turn_neck);
          }
        }
        break;
      }
    }
  }
  return res;
}

TEST(GoldenPhysics, ReplaysEveryRecordedScenario) {
  std::vector<std::string> files;
  for (const auto& ent : std::filesystem::directory_iterator(kDir)) {
    const std::string n = ent.path().filename().string();
    if (n.find(".txt") != std::string::npos && n != "README.txt") files.push_back(ent.path().string());
  }
  std::sort(files.begin(), files.end());
  ASSERT_FALSE(files.empty()) << "no traces in " << kDir;

  int scenarios = 0, cycles = 0, messages = 0, values = 0, failed = 0, known = 0;
  for (const std::string& f : files) {
    const ScenarioResult r = replay(f);
    ++scenarios;
    cycles += r.cycles;
    messages += r.comparisons;
    values += r.values;
    const auto km = kKnownMismatch.find(r.name);
    const bool ok = r.error.empty() && r.mismatches.empty() && r.comparisons > 0;
    std::string note;
    if (r.referee_modes) note += " (referee mode changes adopted: " + std::to_string(r.referee_modes) + ")";
    if (r.referee_placements)
      note += " (referee random placements adopted: " + std::to_string(r.referee_placements) + ")";
    std::printf("  %-36s %4d cycles %5d fullstates %7d values  %s%s\n", r.name.c_str(), r.cycles,
                r.comparisons, r.values,
                ok ? "OK" : (km != kKnownMismatch.end() ? "KNOWN MISMATCH" : "MISMATCH"), note.c_str());
    if (!r.error.empty()) std::printf("      error: %s\n", r.error.c_str());
    for (std::size_t i = 0; i < r.mismatches.size() && i < 8; ++i) {
      const Mismatch& m = r.mismatches[i];
      std::printf("      line %d %s: server %.9g, sim %.9g\n", m.line, m.what.c_str(), m.expected, m.got);
    }
    if (r.mismatches.size() > 8)
      std::printf("      ... %zu mismatching values in all\n", r.mismatches.size());
    if (!ok) {
      if (km != kKnownMismatch.end()) {
        ++known;
        std::printf("      known mismatch: %s\n", km->second.c_str());
      } else {
        ++failed;
        ADD_FAILURE() << r.name << ": " << r.mismatches.size() << " mismatching values" << r.error;
      }
    }
  }
  std::printf(
      "golden physics: %d scenarios, %d cycles, %d fullstate messages, %d values compared; "
      "%d mismatching scenarios, %d known mismatches\n",
      scenarios, cycles, messages, values, failed, known);
}

}  // namespace
