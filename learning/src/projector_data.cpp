#include "unison/learning/projector_data.hpp"

#include <algorithm>
#include <cmath>
#include <thread>

#include "unison/sim/world.hpp"
#include "unison/skills/skills.hpp"

namespace unison {

ProjectorEpisode run_projector_episode(const ServerParams& sp, const PlayerType& type,
                                       const PlayerState& start, const predictor::TargetState& target,
                                       Rng& rng, const ProjectorEpisodeConfig& cfg) {
  const std::span<const PlayerType> types(&type, 1);
  const sim::SimParams prm{sp, types};
  sim::WorldState w;
  w.mode = PlayMode::PlayOn;
  w.ball.pos = Vec2{0.0, 1000.0};  // far outside: no ball collisions, the ball never moves
  w.players.push_back(start);
  w.players.front().type_id = 0;  // index into `types`

  skills::SkillContext c{prm, w.players.front(), w.ball, PlayMode::PlayOn};
  ProjectorEpisode ep;
  ep.target = target;
  ep.states.reserve(static_cast<std::size_t>(cfg.max_cycles) + 1);
  ep.states.push_back(w.players.front());
  for (int k = 0; k <= cfg.max_cycles; ++k) {
    c.self = w.players.front();
    const auto cmd = predictor::drive_to_state(c, target, cfg.drive);
    if (!cmd) {
      ep.reached = true;
      break;
    }
    if (k == cfg.max_cycles) break;
    sim::apply_command(w, 0, *cmd, prm, rng);
    sim::advance(w, prm, rng);
    ep.states.push_back(w.players.front());
  }
  return ep;
}

ProjectorEpisodeGenerator::ProjectorEpisodeGenerator(const ServerParams& sp, const PlayerType& type,
                                                     ProjectorEpisodeConfig cfg)
    : sp_(sp), type_(type), cfg_(cfg) {}

PlayerState ProjectorEpisodeGenerator::random_start(Rng& rng) const {
  const double hx = ServerParams::kPitchLength / 2 + cfg_.pitch_margin;
  const double hy = ServerParams::kPitchWidth / 2 + cfg_.pitch_margin;
  PlayerState p;
  p.id = PlayerId{Side::Left, Unum{1}};
  p.type_id = 0;
  p.pos = {rng.uniform(-hx, hx), rng.uniform(-hy, hy)};
  p.body = Angle::deg(rng.uniform(-180.0, 180.0));
  p.effort = type_.effort_max;
  p.stamina = sp_.stamina_max;
  p.capacity = sp_.stamina_capacity;
  if (rng.uniform(0.0, 1.0) < cfg_.moving_start_share) {
    // Speeds as rcssserver keeps them (after decay): up to the running speed of the type.
    const double vmax = type_.real_speed_max(sp_.max_dash_power) * type_.player_decay;
    const double speed = rng.uniform(0.0, vmax);
    // Mostly along the body (a running player), sometimes any direction (after a collision/turn).
    const Angle dir = rng.uniform(0.0, 1.0) < 0.7 ? p.body + Angle::deg(rng.uniform(-20.0, 20.0))
                                                  : Angle::deg(rng.uniform(-180.0, 180.0));
    p.vel = Vec2::polar(speed, dir);
  }
  return p;
}

predictor::TargetState ProjectorEpisodeGenerator::random_target(const Vec2& from, Rng& rng) const {
  const double hx = ServerParams::kPitchLength / 2 + cfg_.pitch_margin;
  const double hy = ServerParams::kPitchWidth / 2 + cfg_.pitch_margin;
  predictor::TargetState t;
  const double d = rng.uniform(0.0, cfg_.max_target_distance);
  const Vec2 p = from + Vec2::polar(d, Angle::deg(rng.uniform(-180.0, 180.0)));
  t.pos = {std::clamp(p.x, -hx, hx), std::clamp(p.y, -hy, hy)};
  t.body = Angle::deg(rng.uniform(-180.0, 180.0));
  if (rng.uniform(0.0, 1.0) >= cfg_.standing_share) {
    const double vmax = type_.real_speed_max(sp_.max_dash_power) * type_.player_decay;
    t.speed = rng.uniform(cfg_.drive.moving_speed, cfg_.max_target_speed_share * vmax);
  }
  return t;
}

void ProjectorEpisodeGenerator::generate_episode(std::int64_t id, Rng& rng, DatasetBuilder& out) {
  const PlayerState start = random_start(rng);
  const predictor::TargetState target = random_target(start.pos, rng);
  ProjectorEpisode ep = run_projector_episode(sp_, type_, start, target, rng, cfg_);
  ++run_;
  if (ep.reached) {
    const int total = ep.cycles();
    for (int k = 0; k < total; ++k) {
      if (k > 0 && rng.uniform(0.0, 1.0) >= cfg_.intermediate_share) continue;
      const auto f = predictor::projector_features(
          predictor::MotionState::of(ep.states[static_cast<std::size_t>(k)]), target, type_, sp_);
      const double y = static_cast<double>(total - k);
      out.add(id, f, std::span<const double>(&y, 1));
    }
  } else {
    ++dropped_;
  }
  if (record_ != nullptr) record_->push_back(std::move(ep));
}

std::uint64_t episode_seed(std::uint64_t seed, std::int64_t id) {
  // splitmix64 (Steele, Lea & Flood 2014) over the seed and the id.
  std::uint64_t z = seed * 0x9E3779B97F4A7C15ULL + static_cast<std::uint64_t>(id) + 0x632BE59BD9B4E019ULL;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  return z ^ (z >> 31);
}

Dataset generate_patterns(const std::function<std::unique_ptr<EpisodeGenerator>()>& make,
                          std::int64_t min_patterns, std::uint64_t seed, int threads,
                          ParallelGenerationStats* stats) {
  threads = std::max(1, threads);
  std::vector<std::unique_ptr<EpisodeGenerator>> gens;
  for (int t = 0; t < threads; ++t) gens.push_back(make());
  const int n_in = gens.front()->num_inputs(), n_out = gens.front()->num_outputs();

  std::vector<Dataset> episodes;  // by id
  std::int64_t total = 0, empty = 0;
  const std::int64_t batch = 64 * threads;
  while (total < min_patterns) {
    const auto first = static_cast<std::int64_t>(episodes.size());
    std::vector<Dataset> round(static_cast<std::size_t>(batch));
    auto work = [&](int t) {
      for (std::int64_t i = t; i < batch; i += threads) {
        SeededRng rng(episode_seed(seed, first + i));
        DatasetBuilder b(n_in, n_out);
        gens[static_cast<std::size_t>(t)]->generate_episode(first + i, rng, b);
        round[static_cast<std::size_t>(i)] = b.build();
      }
    };
    std::vector<std::thread> pool;
    for (int t = 1; t < threads; ++t) pool.emplace_back(work, t);
    work(0);
    for (auto& th : pool) th.join();
    for (auto& d : round) {
      if (total >= min_patterns) break;  // keep exactly the episodes up to the first reaching the count
      total += d.size();
      if (d.size() == 0) ++empty;
      episodes.push_back(std::move(d));
    }
  }
  Dataset out;
  out.x.resize(total, n_in);
  out.y.resize(total, n_out);
  out.episode.reserve(static_cast<std::size_t>(total));
  Eigen::Index row = 0;
  for (const Dataset& d : episodes) {
    if (d.size() == 0) continue;
    out.x.middleRows(row, d.size()) = d.x;
    out.y.middleRows(row, d.size()) = d.y;
    out.episode.insert(out.episode.end(), d.episode.begin(), d.episode.end());
    row += d.size();
  }
  if (stats != nullptr) *stats = {static_cast<std::int64_t>(episodes.size()), empty};
  return out;
}

}  // namespace unison
