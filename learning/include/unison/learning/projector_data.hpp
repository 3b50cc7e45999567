#pragma once
// Training patterns of the neural projector P (paper section 3.2, fig. 2): a player is put in a
// random start state ζs and drives with the agent's go-to-state driver (unison::predictor
// drive_to_state, built on skills::go_to_pose) to a random target state ζt, in core/sim WITH the
// server's noise (player_rand on every move and turn, drawn from the episode's Rng). The label
// is the number of cycles (commands) it took. The start and a random share of the intermediate
// states s_k of an episode that reached its target after T cycles become patterns
// <<s_k, ζt>, T - k>, so one episode gives several patterns; they are strongly correlated, so
// data sets are split by episode.
//
// Player type: the episodes use the type given (type 0 for the shipped weights); the features
// scale lengths by the type's top speed (see unison/predictor/features.hpp).

#include <cstdint>
#include <functional>
#include <memory>
#include <vector>

#include "unison/learning/dataset.hpp"
#include "unison/model/params.hpp"
#include "unison/model/state.hpp"
#include "unison/predictor/drive.hpp"
#include "unison/predictor/features.hpp"

namespace unison {

struct ProjectorEpisodeConfig {
  /// [m] target drawn uniformly up to this far from the start
  double max_target_distance = predictor::kProjectorTrainingDistance;
  double standing_share = 0.5;      ///< share of targets with speed 0 (the rest: a moving arrival)
  double moving_start_share = 0.5;  ///< share of starts with a non-zero velocity
  /// Share of an episode's intermediate states (after the start) that become patterns; the start
  /// state always does. Below 1 it spreads a pattern budget over more episodes and keeps states at
  /// rest (only ever a start) from being swamped by running states.
  double intermediate_share = 0.25;
  double max_target_speed_share = 0.75;  ///< target speeds up to this share of the running speed
  double pitch_margin = 3.0;             ///< [m] starts and targets lie within the pitch plus this margin
  int max_cycles = 200;                  ///< [cycles] an episode not reaching its target by then is dropped
  predictor::DriveParams drive{};        ///< tolerances of "the target state is reached"
};

/// One recorded drive: states[0] is the start, states[k] the state after k cycles (k commands).
struct ProjectorEpisode {
  predictor::TargetState target{};
  std::vector<PlayerState> states;
  bool reached = false;  ///< then cycles() commands took the player into the target state
  [[nodiscard]] int cycles() const { return static_cast<int>(states.size()) - 1; }
};

/// Drives `start` to `target` in core/sim with noise from rng (play_on, no ball in reach, no
/// other player) until predictor::state_reached or cfg.max_cycles.
[[nodiscard]] ProjectorEpisode run_projector_episode(const ServerParams& sp, const PlayerType& type,
                                                     const PlayerState& start,
                                                     const predictor::TargetState& target, Rng& rng,
                                                     const ProjectorEpisodeConfig& cfg = {});

class ProjectorEpisodeGenerator final : public EpisodeGenerator {
 public:
  /// sp and type are copied.
  ProjectorEpisodeGenerator(const ServerParams& sp, const PlayerType& type, ProjectorEpisodeConfig cfg = {});

  [[nodiscard]] int num_inputs() const override { return predictor::kProjectorNumFeatures; }
  [[nodiscard]] int num_outputs() const override { return 1; }
  /// Draws ζs and ζt from rng, drives, and on success adds one pattern per state before the end.
  void generate_episode(std::int64_t id, Rng& rng, DatasetBuilder& out) override;

  /// Random start and target state (what generate_episode draws first).
  [[nodiscard]] PlayerState random_start(Rng& rng) const;
  [[nodiscard]] predictor::TargetState random_target(const Vec2& from, Rng& rng) const;

  /// When set, every episode run (reached or not) is appended here (tests, diagnostics).
  void record_to(std::vector<ProjectorEpisode>* sink) { record_ = sink; }
  [[nodiscard]] std::int64_t episodes_run() const { return run_; }
  [[nodiscard]] std::int64_t episodes_dropped() const { return dropped_; }

 private:
  ServerParams sp_;
  PlayerType type_;
  ProjectorEpisodeConfig cfg_;
  std::vector<ProjectorEpisode>* record_ = nullptr;
  std::int64_t run_ = 0, dropped_ = 0;
};

/// The Rng seed of episode `id` of a run seeded with `seed` (splitmix64 of both), so that every
/// episode's data depends only on (seed, id), not on the thread that made it.
[[nodiscard]] std::uint64_t episode_seed(std::uint64_t seed, std::int64_t id);

struct ParallelGenerationStats {
  std::int64_t episodes = 0;        ///< episodes run for the data set (ids 0..episodes-1)
  std::int64_t empty_episodes = 0;  ///< of those: episodes that gave no pattern (dropped)
};

/// Runs episodes 0, 1, 2, ... (episode e with SeededRng(episode_seed(seed, e))) on `threads`
/// threads, each with its own generator from `make`, until at least min_patterns patterns are
/// collected; the data set holds the patterns of episodes 0..E-1 in id order, E the first count
/// reaching min_patterns. Identical for any thread count.
[[nodiscard]] Dataset generate_patterns(const std::function<std::unique_ptr<EpisodeGenerator>()>& make,
                                        std::int64_t min_patterns, std::uint64_t seed, int threads,
                                        ParallelGenerationStats* stats = nullptr);

}  // namespace unison
