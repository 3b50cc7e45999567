#pragma once
// Hand-built team views for the coordination tests (global frame, we play left: x to +52.5).
#include <gtest/gtest.h>

#include <string>

#include "unison/coordination/cost_model.hpp"
#include "unison/coordination/team_assignment.hpp"
#include "unison/formation/formation.hpp"
#include "unison/predictor/projector.hpp"
#include "unison/test_support/formations.hpp"

namespace unison::coordination::test {

inline const FormationSet& formations() { return test_support::shipped_formations(); }

struct Env {
  ServerParams sp{};
  std::vector<PlayerType> types{PlayerType{}};
  predictor::Projector proj = [] {
    auto p = predictor::Projector::load(std::string(UNISON_SOURCE_DIR) + "/learning/models/projector.nn",
                                        ServerParams{}, PlayerType{});
    if (!p) throw std::runtime_error(p.error().to_string());
    return std::move(*p);
  }();
  CostModel model() const { return CostModel(proj, sim::SimParams{sp, types}); }
};

inline Mate mate(Unum u, Vec2 pos, double body_deg = 0.0, bool goalie = false) {
  Mate m;
  m.unum = u;
  m.goalie = goalie;
  m.state.pos = pos;
  m.state.body = Angle::deg(body_deg);
  m.sigma = 0.1;
  return m;
}

/// A view with the given mates (sorted by unum by the caller), ball and opponents, play-on.
inline TeamView view(Unum viewer, std::vector<Mate> mates, Vec2 ball, Vec2 ball_vel = {},
                     std::vector<Vec2> opps = {}) {
  TeamView v;
  v.viewer = viewer;
  v.side = Side::Left;
  v.mode = PlayMode::PlayOn;
  v.time = 100;
  v.ball_known = true;
  v.ball = BallState{ball, ball_vel, {}};
  v.ball_sigma = 0.1;
  v.mates = std::move(mates);
  for (const auto& o : opps) v.opps.push_back(Opponent{o, {}, false});
  return v;
}

/// A full team: goalie 1 in its goal, field players 2..11 spread over our half.
inline std::vector<Mate> team() {
  std::vector<Mate> t;
  t.push_back(mate(1, {-50.0, 0.0}, 0.0, true));
  const Vec2 pos[10] = {{-35, -15}, {-35, -5},  {-35, 5},  {-35, 15}, {-20, -10},
                        {-20, 10},  {-10, -20}, {-10, 20}, {-5, -5},  {-5, 5}};
  for (int i = 0; i < 10; ++i) t.push_back(mate(static_cast<Unum>(i + 2), pos[i]));
  return t;
}

/// How many teammates have a ball-handling task.
inline int ball_handlers(const TeamAssignment& a) { return static_cast<int>(a.ball_handlers().size()); }

inline const Entry& entry(const TeamAssignment& a, Unum u) {
  const Entry* e = a.of(u);
  if (!e) throw std::runtime_error("no entry for " + std::to_string(u));
  return *e;
}

}  // namespace unison::coordination::test
