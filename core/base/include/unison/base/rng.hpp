#pragma once
// Random numbers come in through an Rng& (no global RNG): one seed reproduces a whole match.

#include <cstdint>
#include <random>

namespace unison {

class Rng {
 public:
  virtual ~Rng() = default;
  /// Uniform in [lo, hi).
  virtual double uniform(double lo, double hi) = 0;
  /// Normal with the given mean and standard deviation.
  virtual double normal(double mean, double stddev) = 0;
  /// Uniform integer in [lo, hi].
  virtual std::int64_t uniform_int(std::int64_t lo, std::int64_t hi) = 0;
  /// True with probability p.
  bool bernoulli(double p) { return uniform(0.0, 1.0) < p; }
};

/// std::mt19937_64 behind the Rng interface. Distributions are written out by hand so that the
/// same seed gives the same numbers with any standard library.
class SeededRng final : public Rng {
 public:
  explicit SeededRng(std::uint64_t seed) : engine_(seed) {}
  double uniform(double lo, double hi) override {
    const double u = static_cast<double>(engine_() >> 11) * 0x1.0p-53;  // [0,1)
    return lo + (hi - lo) * u;
  }
  double normal(double mean, double stddev) override;
  std::int64_t uniform_int(std::int64_t lo, std::int64_t hi) override {
    const auto span = static_cast<std::uint64_t>(hi - lo) + 1;
    return lo + static_cast<std::int64_t>(span == 0 ? engine_() : engine_() % span);
  }

 private:
  std::mt19937_64 engine_;
  bool has_spare_ = false;
  double spare_ = 0.0;
};

/// Never random: uniform gives the midpoint, normal the mean (noise-off physics, tests).
class ZeroNoiseRng final : public Rng {
 public:
  double uniform(double lo, double hi) override { return 0.5 * (lo + hi); }
  double normal(double mean, double) override { return mean; }
  std::int64_t uniform_int(std::int64_t lo, std::int64_t) override { return lo; }
};

}  // namespace unison
