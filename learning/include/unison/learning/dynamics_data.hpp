#pragma once
// Training transitions of the learned dynamics Δ (paper eq. 6): a player of the given type in a
// random state receives a random sequence of body commands (dashes of random power and
// direction, turns of random moment, or nothing) and core/sim steps it WITH the server's noise;
// every cycle <<state, command>, next state> is one pattern (features and outputs by
// unison/predictor/dynamics.hpp). An episode is one such sequence; split by episode.

#include "unison/learning/dataset.hpp"
#include "unison/model/params.hpp"
#include "unison/predictor/dynamics.hpp"

namespace unison {

struct DynamicsEpisodeConfig {
  int cycles = 20;           ///< [cycles] commands per episode
  double dash_share = 0.55;  ///< share of cycles with a dash
  double turn_share = 0.3;   ///< share of cycles with a turn (the rest: no body command)
  double tired_share = 0.2;  ///< share of episodes starting with a random effort below effort_max
};

class DynamicsEpisodeGenerator final : public EpisodeGenerator {
 public:
  DynamicsEpisodeGenerator(const ServerParams& sp, const PlayerType& type, DynamicsEpisodeConfig cfg = {});
  [[nodiscard]] int num_inputs() const override { return predictor::kDynamicsNumFeatures; }
  [[nodiscard]] int num_outputs() const override { return predictor::kDynamicsNumOutputs; }
  void generate_episode(std::int64_t id, Rng& rng, DatasetBuilder& out) override;
  /// A random body command as generate_episode draws it (nullopt: none).
  [[nodiscard]] std::optional<BodyCommand> random_command(Rng& rng) const;

 private:
  ServerParams sp_;
  PlayerType type_;
  DynamicsEpisodeConfig cfg_;
};

}  // namespace unison
