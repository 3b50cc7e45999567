#include "unison/learning/dataset.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <string>
#include <unordered_map>

namespace unison {

Expected<void> Dataset::validate() const {
  if (y.rows() != x.rows() || static_cast<Eigen::Index>(episode.size()) != x.rows()) {
    return unexpected("dataset has " + std::to_string(x.rows()) + " inputs rows, " +
                      std::to_string(y.rows()) + " output rows and " + std::to_string(episode.size()) +
                      " episode ids");
  }
  for (Eigen::Index i = 0; i < x.rows(); ++i) {
    if (!x.row(i).allFinite() || !y.row(i).allFinite()) {
      return unexpected("pattern " + std::to_string(i) + " (episode " + std::to_string(episode[i]) +
                        ") has a non-finite number");
    }
  }
  return {};
}

Dataset Dataset::rows(std::span<const Eigen::Index> which) const {
  Dataset d;
  const auto n = static_cast<Eigen::Index>(which.size());
  d.x.resize(n, x.cols());
  d.y.resize(n, y.cols());
  d.episode.resize(which.size());
  for (Eigen::Index i = 0; i < n; ++i) {
    const Eigen::Index r = which[static_cast<std::size_t>(i)];
    d.x.row(i) = x.row(r);
    d.y.row(i) = y.row(r);
    d.episode[static_cast<std::size_t>(i)] = episode[static_cast<std::size_t>(r)];
  }
  return d;
}

void DatasetBuilder::add(std::int64_t episode, std::span<const double> x, std::span<const double> y) {
  assert(static_cast<int>(x.size()) == n_in_ && static_cast<int>(y.size()) == n_out_);
  x_.insert(x_.end(), x.begin(), x.end());
  y_.insert(y_.end(), y.begin(), y.end());
  episode_.push_back(episode);
}

Dataset DatasetBuilder::build() const {
  using RowMajor = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
  Dataset d;
  const Eigen::Index n = size();
  d.x = Eigen::Map<const RowMajor>(x_.data(), n, n_in_);
  d.y = Eigen::Map<const RowMajor>(y_.data(), n, n_out_);
  d.episode = episode_;
  return d;
}

Dataset generate_dataset(EpisodeGenerator& gen, std::int64_t episodes, Rng& rng, std::int64_t first_id) {
  DatasetBuilder b(gen.num_inputs(), gen.num_outputs());
  for (std::int64_t e = 0; e < episodes; ++e) gen.generate_episode(first_id + e, rng, b);
  return b.build();
}

DatasetSplit split_by_episode(const Dataset& d, double train_fraction, double validation_fraction, Rng& rng) {
  assert(train_fraction >= 0 && validation_fraction >= 0 &&
         train_fraction + validation_fraction <= 1.0 + 1e-12);
  // Distinct ids in order of first appearance, so the result does not depend on hashing.
  std::vector<std::int64_t> ids;
  std::unordered_map<std::int64_t, int> set_of;
  for (std::int64_t e : d.episode) {
    if (set_of.emplace(e, 0).second) ids.push_back(e);
  }
  // Fisher-Yates with the project's Rng (portable, unlike std::shuffle's use of the engine).
  for (std::size_t i = ids.size(); i > 1; --i) {
    const auto j = static_cast<std::size_t>(rng.uniform_int(0, static_cast<std::int64_t>(i) - 1));
    std::swap(ids[i - 1], ids[j]);
  }
  const auto n = static_cast<double>(ids.size());
  const auto n_train = static_cast<std::size_t>(std::llround(train_fraction * n));
  const auto n_val =
      std::min(ids.size() - n_train, static_cast<std::size_t>(std::llround(validation_fraction * n)));
  for (std::size_t i = 0; i < ids.size(); ++i) set_of[ids[i]] = i < n_train ? 0 : i < n_train + n_val ? 1 : 2;
  std::vector<Eigen::Index> rows[3];
  for (std::size_t i = 0; i < d.episode.size(); ++i)
    rows[set_of[d.episode[i]]].push_back(static_cast<Eigen::Index>(i));
  return {d.rows(rows[0]), d.rows(rows[1]), d.rows(rows[2])};
}

}  // namespace unison
