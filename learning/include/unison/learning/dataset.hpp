#pragma once
// Training patterns for the networks of the paper (projector P: <<ζs, ζt>, time>; model Δ),
// with the episode each pattern came from, so that patterns of one episode (strongly correlated:
// the same drive from ζs to ζt) never end up on both sides of a train/validation/test split.

#include <Eigen/Core>
#include <cstdint>
#include <span>
#include <vector>

#include "unison/base/expected.hpp"
#include "unison/base/rng.hpp"

namespace unison {

/// Patterns by row: x (N x inputs), y (N x outputs), episode[i] = episode id of row i.
struct Dataset {
  Eigen::MatrixXd x;
  Eigen::MatrixXd y;
  std::vector<std::int64_t> episode;

  [[nodiscard]] Eigen::Index size() const { return x.rows(); }
  [[nodiscard]] Eigen::Index num_inputs() const { return x.cols(); }
  [[nodiscard]] Eigen::Index num_outputs() const { return y.cols(); }
  /// Row counts agree and every number is finite.
  [[nodiscard]] Expected<void> validate() const;
  /// The given rows, in that order.
  [[nodiscard]] Dataset rows(std::span<const Eigen::Index> which) const;
};

/// Collects patterns one at a time (a generator's output), then hands out a Dataset.
class DatasetBuilder {
 public:
  DatasetBuilder(int num_inputs, int num_outputs) : n_in_(num_inputs), n_out_(num_outputs) {}
  /// Adds one pattern; x.size() == num_inputs, y.size() == num_outputs.
  void add(std::int64_t episode, std::span<const double> x, std::span<const double> y);
  [[nodiscard]] Eigen::Index size() const { return static_cast<Eigen::Index>(episode_.size()); }
  [[nodiscard]] Dataset build() const;

 private:
  int n_in_, n_out_;
  std::vector<double> x_, y_;
  std::vector<std::int64_t> episode_;
};

/// The plug for a source of training episodes: later the core/sim-based generator that drives a
/// simulated player from a random start state ζs to a random target state ζt and labels the
/// pattern with the time it took (paper fig. 2). One call produces one whole episode's patterns.
class EpisodeGenerator {
 public:
  virtual ~EpisodeGenerator() = default;
  [[nodiscard]] virtual int num_inputs() const = 0;
  [[nodiscard]] virtual int num_outputs() const = 0;
  /// Appends the patterns of episode `id` to out; all randomness from rng.
  virtual void generate_episode(std::int64_t id, Rng& rng, DatasetBuilder& out) = 0;
};

/// Runs episodes first_id .. first_id + episodes - 1 of the generator.
[[nodiscard]] Dataset generate_dataset(EpisodeGenerator& gen, std::int64_t episodes, Rng& rng,
                                       std::int64_t first_id = 0);

struct DatasetSplit {
  Dataset train, validation, test;
};

/// Splits by EPISODE: the distinct episode ids are shuffled with rng and the first
/// train_fraction of them go to train, the next validation_fraction to validation, the rest to
/// test (each set keeps the patterns' original order). Fractions in [0, 1], sum <= 1.
[[nodiscard]] DatasetSplit split_by_episode(const Dataset& d, double train_fraction,
                                            double validation_fraction, Rng& rng);

}  // namespace unison
