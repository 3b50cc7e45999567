// unison-train: regenerates a network's training data in core/sim and trains it with iRprop+.
//
//   unison-train projector --patterns 300000 --seed 1 [--out learning/models/projector.nn]
//                          [--threads 2] [--hidden 32,32] [--max-epochs 1000] [--patience 100]
//   unison-train dynamics  --patterns 200000 --seed 1 [--out learning/models/dynamics.nn] ...
//
// Prints the data-set sizes, the train/validation/test mean absolute error in cycles, the MAE of
// the best constant predictor (the training median) for comparison, the epochs and wall times,
// and writes the weight file.

#include <fmt/core.h>

#include <algorithm>
#include <chrono>
#include <ctime>
#include <iostream>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "unison/cli/options.hpp"
#include "unison/learning/dynamics_data.hpp"
#include "unison/learning/projector_data.hpp"
#include "unison/learning/trainer.hpp"
#include "unison/predictor/dynamics.hpp"
#include "unison/predictor/projector.hpp"

namespace po = unison::cli::po;
using namespace unison;

namespace {

using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}
/// CPU time of the process so far [s] (all threads): the wall time depends on what else runs.
double cpu_seconds() { return static_cast<double>(std::clock()) / CLOCKS_PER_SEC; }

double median_of(const Eigen::MatrixXd& y) {
  std::vector<double> v(y.data(), y.data() + y.size());
  std::nth_element(v.begin(), v.begin() + static_cast<long>(v.size() / 2), v.end());
  return v[v.size() / 2];
}

std::vector<int> parse_hidden(const std::string& s) {
  std::vector<int> out;
  std::stringstream in(s);
  std::string tok;
  while (std::getline(in, tok, ',')) out.push_back(std::stoi(tok));
  return out;
}

struct Options {
  std::int64_t patterns = 300000;
  std::uint64_t seed = 1;
  std::string out;
  int threads = 2;
  std::string hidden = "32,32";
  int max_epochs = 1000;
  int patience = 100;
  int report_every = 100;
};

// iRprop+ with the options' network shape and early stopping, printing the validation error every
// --report-every epochs. An error is printed; the caller exits with 1.
std::optional<TrainResult> train_reporting(const DatasetSplit& split, const Options& o, std::string_view kind,
                                           std::string_view feature_set, Clock::time_point t1) {
  TrainerConfig cfg;
  cfg.hidden = parse_hidden(o.hidden);
  cfg.max_epochs = o.max_epochs;
  cfg.patience = o.patience;
  cfg.seed = o.seed;
  cfg.threads = o.threads;
  cfg.kind = std::string(kind);
  cfg.feature_set = std::string(feature_set);
  auto res = train_mlp(split.train, split.validation, cfg, [&](const EpochRecord& r) {
    if (o.report_every > 0 && r.epoch % o.report_every == 0) {
      fmt::print("  epoch {:5d}  train loss {:.6f}  validation MAE {:.4f}  ({:.0f} s)\n", r.epoch,
                 r.train_loss, r.validation_mae, seconds_since(t1));
      std::fflush(stdout);
    }
  });
  if (!res) {
    std::cerr << "unison-train: " << res.error().to_string() << "\n";
    return std::nullopt;
  }
  return std::move(*res);
}

int save_reporting(const MlpModel& model, const std::string& path) {
  if (auto ok = save_model(model, path); !ok) {
    std::cerr << "unison-train: " << ok.error().to_string() << "\n";
    return 1;
  }
  fmt::print("wrote {}\n", path);
  return 0;
}

int train_projector(const Options& o) {
  const ServerParams sp;  // rcssserver's defaults (the competition values)
  const PlayerType type = PlayerType::default_type(sp);
  fmt::print("projector: feature set {}, {} features, player type 0, server noise player_rand {}\n",
             predictor::kProjectorFeatureSet, predictor::kProjectorNumFeatures, sp.player_rand);

  const auto t0 = Clock::now();
  ParallelGenerationStats gs;
  const Dataset all = generate_patterns([&] { return std::make_unique<ProjectorEpisodeGenerator>(sp, type); },
                                        o.patterns, o.seed, o.threads, &gs);
  const double t_gen = seconds_since(t0);
  SeededRng split_rng(o.seed ^ 0x5EEDULL);
  const DatasetSplit split = split_by_episode(all, 0.7, 0.15, split_rng);
  fmt::print("data: {} patterns from {} episodes ({} dropped: target not reached in {} cycles), {:.1f} s\n",
             all.size(), gs.episodes, gs.empty_episodes, ProjectorEpisodeConfig{}.max_cycles, t_gen);
  fmt::print("split by episode: train {}, validation {}, test {} patterns\n", split.train.size(),
             split.validation.size(), split.test.size());
  fmt::print("labels: mean {:.2f} cycles, max {:.0f}\n", all.y.mean(), all.y.maxCoeff());

  const auto t1 = Clock::now();
  auto res = train_reporting(split, o, predictor::kProjectorKind, predictor::kProjectorFeatureSet, t1);
  if (!res) return 1;
  const double t_train = seconds_since(t1);
  const double test_mae = mean_absolute_error(res->model, split.test);
  const double med = median_of(split.train.y);
  const double const_mae = (split.test.y.array() - med).abs().mean();
  fmt::print("network: {} -> {} -> 1, tanh hidden, linear output; {} epochs, best {}\n",
             predictor::kProjectorNumFeatures, o.hidden, res->epochs_run, res->best_epoch);
  fmt::print(
      "MAE [cycles]: train {:.3f}  validation {:.3f}  test {:.3f}   (constant predictor {:.0f}: test "
      "{:.3f})\n",
      res->train_mae, res->validation_mae, test_mae, med, const_mae);
  fmt::print("time: data {:.1f} s, training {:.1f} s, total {:.1f} s wall on {} threads ({:.1f} s CPU)\n",
             t_gen, t_train, seconds_since(t0), o.threads, cpu_seconds());
  return save_reporting(res->model, o.out);
}

// Per-output MAE of a model on d [raw units].
Eigen::VectorXd per_output_mae(const MlpModel& m, const Dataset& d) {
  const Eigen::MatrixXd pred = m.predict_batch(d.x.transpose());
  return (pred - d.y.transpose()).cwiseAbs().rowwise().mean();
}

int train_dynamics(const Options& o) {
  const ServerParams sp;
  const PlayerType type = PlayerType::default_type(sp);
  fmt::print(
      "dynamics: feature set {}, {} features -> {} outputs, player type 0, server noise player_rand {}\n",
      predictor::kDynamicsFeatureSet, predictor::kDynamicsNumFeatures, predictor::kDynamicsNumOutputs,
      sp.player_rand);
  const auto t0 = Clock::now();
  ParallelGenerationStats gs;
  const Dataset all = generate_patterns([&] { return std::make_unique<DynamicsEpisodeGenerator>(sp, type); },
                                        o.patterns, o.seed, o.threads, &gs);
  const double t_gen = seconds_since(t0);
  SeededRng split_rng(o.seed ^ 0x5EEDULL);
  const DatasetSplit split = split_by_episode(all, 0.7, 0.15, split_rng);
  fmt::print(
      "data: {} transitions from {} episodes, {:.1f} s; split by episode: train {}, validation {}, test {}\n",
      all.size(), gs.episodes, t_gen, split.train.size(), split.validation.size(), split.test.size());
  const auto t1 = Clock::now();
  auto res = train_reporting(split, o, predictor::kDynamicsKind, predictor::kDynamicsFeatureSet, t1);
  if (!res) return 1;
  const double t_train = seconds_since(t1);
  const Eigen::VectorXd test = per_output_mae(res->model, split.test);
  fmt::print("network: {} -> {} -> {}; {} epochs, best {}\n", predictor::kDynamicsNumFeatures, o.hidden,
             predictor::kDynamicsNumOutputs, res->epochs_run, res->best_epoch);
  const char* names[] = {"dx [m]", "dy [m]", "vx' [m/cycle]", "vy' [m/cycle]", "dbody [deg]"};
  for (int k = 0; k < predictor::kDynamicsNumOutputs; ++k) {
    Eigen::MatrixXd col = split.train.y.col(k);
    const double med = median_of(col);
    const double cmae = (split.test.y.col(k).array() - med).abs().mean();
    fmt::print("  test MAE {:14s} {:.4f}   (constant predictor {:.4f})\n", names[k], test(k), cmae);
  }
  fmt::print("MAE (mean over outputs): train {:.4f}  validation {:.4f}  test {:.4f}\n", res->train_mae,
             res->validation_mae, mean_absolute_error(res->model, split.test));
  fmt::print("time: data {:.1f} s, training {:.1f} s, total {:.1f} s wall on {} threads ({:.1f} s CPU)\n",
             t_gen, t_train, seconds_since(t0), o.threads, cpu_seconds());
  return save_reporting(res->model, o.out);
}

}  // namespace

int main(int argc, char** argv) {
  Options o;
  std::string what;
  po::options_description desc("unison-train <projector|dynamics> [options]");
  desc.add_options()("help,h", "this help")("what", po::value(&what),
                                            "what to train: projector (P) or dynamics (Δ)")(
      "patterns", po::value(&o.patterns)->default_value(o.patterns), "at least this many patterns")(
      "seed", po::value(&o.seed)->default_value(o.seed),
      "seed of the data, the split and the initial weights")(
      "out", po::value(&o.out), "weight file (default learning/models/<what>.nn)")(
      "threads", po::value(&o.threads)->default_value(o.threads), "threads for data generation and training")(
      "hidden", po::value(&o.hidden)->default_value(o.hidden), "hidden layer sizes, comma separated")(
      "max-epochs", po::value(&o.max_epochs)->default_value(o.max_epochs), "iRprop+ epochs at most")(
      "patience", po::value(&o.patience)->default_value(o.patience), "early stopping patience [epochs]")(
      "report-every", po::value(&o.report_every)->default_value(o.report_every),
      "print every N epochs (0: never)");
  po::positional_options_description pos;
  pos.add("what", 1);
  po::variables_map vm;
  if (auto status = cli::parse(
          {.program = "unison-train", .visible = &desc, .positional = &pos, .positional_name = "what"}, argc,
          argv, vm))
    return *status;
  if (o.out.empty()) o.out = "learning/models/" + what + ".nn";
  if (what == "projector") return train_projector(o);
  if (what == "dynamics") return train_dynamics(o);
  std::cerr << "unison-train: unknown network '" << what << "' (known: projector, dynamics)\n";
  return 2;
}
