#include "unison/worldmodel/localization.hpp"

#include <ceres/ceres.h>
#include <fmt/format.h>
#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

namespace unison {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kDeg = kPi / 180.0;
/// [m] 1-sigma of rcssserver's rounding of a distance to 0.1 m (Quantize(., 0.1)).
const double kRoundingSigma = 0.1 / std::sqrt(12.0);

/// a wrapped to [-pi, pi): a minus a whole number of turns, so its derivative is 1 (Jets too) and
/// it costs a floor instead of the sin, cos and atan2 of atan2(sin a, cos a).
template <typename T>
T wrap(const T& a) {
  using std::floor;
  return a - T(2.0 * kPi) * floor((a + T(kPi)) / T(2.0 * kPi));
}

/// The head angle lives on the circle: Plus/Minus wrap to (-pi, pi], so the solver never
/// sees the 2*pi jump.
struct AngleManifoldFunctor {
  template <typename T>
  bool Plus(const T* x, const T* delta, T* x_plus_delta) const {
    x_plus_delta[0] = wrap(x[0] + delta[0]);
    return true;
  }
  template <typename T>
  bool Minus(const T* y, const T* x, T* y_minus_x) const {
    y_minus_x[0] = wrap(y[0] - x[0]);
    return true;
  }
};

/// One flag's observation as the fit uses it: landmark position, observed distance and direction
/// [m, rad], the inverse noise of each.
struct FlagTerm {
  double fx, fy, dist, dir_rad, inv_sigma_d, inv_sigma_a;

  /// The normalized distance and direction residuals and, when asked, their derivatives by the
  /// position (row-major 2x2) and the head (2x1), in closed form: d|F - p|/dp = -(F - p)/|F - p|,
  /// d atan2(dy, dx)/dp = (dy, -dx)/|F - p|^2, wrap' = 1.
  void evaluate(const double* pos, double head, double* r, double* jp, double* jh) const {
    const double dx = fx - pos[0], dy = fy - pos[1];
    const double d2 = dx * dx + dy * dy + 1e-12;
    const double d = std::sqrt(d2);
    r[0] = (d - dist) * inv_sigma_d;
    r[1] = wrap(std::atan2(dy, dx) - head - dir_rad) * inv_sigma_a;
    if (jp) {
      jp[0] = -dx / d * inv_sigma_d;
      jp[1] = -dy / d * inv_sigma_d;
      jp[2] = dy / d2 * inv_sigma_a;
      jp[3] = -dx / d2 * inv_sigma_a;
    }
    if (jh) {
      jh[0] = 0.0;
      jh[1] = -inv_sigma_a;
    }
  }
};

/// Every flag of a see in one residual block (2 residuals per flag; parameters pos (2), head
/// (1)), each flag under its own Huber loss: Ceres' fixed cost per residual block (validity checks,
/// the loss correction, the Jacobian writer) was most of a solve with one block per flag. The
/// loss is folded into the residual: r' = g(s) r with g = sqrt(rho(s) / s), s = |r|^2, so that
/// |r'|^2 = rho(s) and the objective is the one of per-flag ceres::HuberLoss blocks; the
/// Jacobian is the exact one of r'.
class FlagsCost final : public ceres::CostFunction {
 public:
  FlagsCost(std::vector<FlagTerm> terms, double robust_k) : terms_(std::move(terms)), k_(robust_k) {
    set_num_residuals(static_cast<int>(2 * terms_.size()));
    mutable_parameter_block_sizes()->assign({2, 1});
  }

  bool Evaluate(double const* const* parameters, double* residuals, double** jacobians) const override {
    const double* pos = parameters[0];
    const double head = parameters[1][0];
    double* jpos = jacobians ? jacobians[0] : nullptr;   // row-major (2n) x 2
    double* jhead = jacobians ? jacobians[1] : nullptr;  // (2n) x 1
    for (std::size_t i = 0; i < terms_.size(); ++i) {
      double r[2], jp[4], jh[2];
      terms_[i].evaluate(pos, head, r, jp, jh);
      const double s = r[0] * r[0] + r[1] * r[1];
      double g = 1.0, dg = 0.0;  // g(s) and dg/ds
      if (s > k_ * k_) {
        const double root = std::sqrt(s);
        const double rho = 2.0 * k_ * root - k_ * k_, rho1 = k_ / root;
        g = std::sqrt(rho / s);
        dg = (rho1 * s - rho) / (2.0 * g * s * s);
      }
      residuals[2 * i] = g * r[0];
      residuals[2 * i + 1] = g * r[1];
      if (!jacobians) continue;
      // d(g r_a) = g dr_a + r_a g'(s) 2 (r_0 dr_0 + r_1 dr_1)
      const auto row = [&](int a, const double* j_of_r0, const double* j_of_r1, int cols, double* out) {
        for (int c = 0; c < cols; ++c) {
          const double ds = 2.0 * (r[0] * j_of_r0[c] + r[1] * j_of_r1[c]);
          out[c] = g * (a == 0 ? j_of_r0[c] : j_of_r1[c]) + r[a] * dg * ds;
        }
      };
      if (jpos) {
        row(0, jp, jp + 2, 2, jpos + 4 * i);
        row(1, jp, jp + 2, 2, jpos + 4 * i + 2);
      }
      if (jhead) {
        row(0, jh, jh + 1, 1, jhead + 2 * i);
        row(1, jh, jh + 1, 1, jhead + 2 * i + 1);
      }
    }
    return true;
  }

  [[nodiscard]] const std::vector<FlagTerm>& terms() const { return terms_; }

 private:
  std::vector<FlagTerm> terms_;
  double k_;
};

/// A line's direction fixes the head: head = normal - sight.
struct LineDirResidual {
  double head_rad, inv_sigma;
  template <typename T>
  bool operator()(const T* head, T* r) const {
    r[0] = wrap(head[0] - T(head_rad)) * T(inv_sigma);
    return true;
  }
};

/// A line's distance: |perpendicular distance / cos(sight)|, sight = normal - head (sendLine).
struct LineDistResidual {
  bool vertical;
  double coord, normal_rad, dist, inv_sigma;
  template <typename T>
  bool operator()(const T* pos, const T* head, T* r) const {
    using std::cos, std::abs;
    const T perp = vertical ? T(coord) - pos[0] : T(coord) - pos[1];
    const T pred = abs(perp / cos(T(normal_rad) - head[0]));
    r[0] = (pred - T(dist)) * T(inv_sigma);
    return true;
  }
};

struct PriorResidual {
  double x, y, head_rad, inv_sigma_p, inv_sigma_h;
  template <typename T>
  bool operator()(const T* pos, const T* head, T* r) const {
    r[0] = (pos[0] - T(x)) * T(inv_sigma_p);
    r[1] = (pos[1] - T(y)) * T(inv_sigma_p);
    r[2] = wrap(head[0] - T(head_rad)) * T(inv_sigma_h);
    return true;
  }
};

/// 1-sigma of an observed landmark distance d [m] with focus distance f [m].
double flag_dist_sigma(double d, double f, const LocalizationParams& p) {
  const double rounding = kRoundingSigma;
  double s = 0.0;
  switch (p.noise) {
    case DistNoise::FocusQuantize: {
      // observed = d - ((f - f_q) + (d - d_q)) / 2; each log-quantization error is uniform
      // within +-q/2 relative, halved by the formula.
      const double a = p.quantize_step_l / 4.0 / std::sqrt(3.0);
      s = std::sqrt(a * a * (d * d + f * f) + rounding * rounding);
      break;
    }
    case DistNoise::LogQuantize: {
      const double a = p.quantize_step_l / 2.0 / std::sqrt(3.0);
      s = std::sqrt(a * a * d * d + rounding * rounding);
      break;
    }
    case DistNoise::Gaussian: s = d * p.land_dist_noise_rate + f * p.land_focus_dist_noise_rate; break;
  }
  return std::max(s, p.min_dist_sigma);
}

/// Lines are always log-quantized (calcLineDist), also in Gaussian mode.
double line_dist_sigma(double d, const LocalizationParams& p) {
  const double a = p.quantize_step_l / 2.0 / std::sqrt(3.0);
  const double rounding = kRoundingSigma;
  return std::max(std::sqrt(a * a * d * d + rounding * rounding), p.min_dist_sigma);
}

/// Normal of a line pointing away from a player at `pos` (sendLine's line_normal).
double line_normal(const LineObservation& l, const Vec2& pos) {
  if (l.vertical) return l.coord >= pos.x ? 0.0 : kPi;
  return l.coord >= pos.y ? kPi / 2 : -kPi / 2;
}

/// Candidate sight angles for an observed line direction (inverse of calcLineDir).
std::vector<double> line_sights(double dir_deg) {
  if (dir_deg < 0) return {(dir_deg + 90.0) * kDeg};
  if (dir_deg > 0) return {(dir_deg - 90.0) * kDeg};
  return {kPi / 2, -kPi / 2};
}

Vec2 relative(const FlagObservation& f) { return Vec2::polar(f.dist, Angle::deg(f.dir)); }

/// Weighted position given a head angle: each flag says pos = F - R(head) * rel, with rel[i] =
/// relative(flags[i]) computed once per see.
Vec2 position_for_head(std::span<const FlagObservation> flags, std::span<const Vec2> rel, double head) {
  Vec2 sum{};
  double wsum = 0.0;
  const Angle h = Angle::rad(head);
  for (std::size_t i = 0; i < flags.size(); ++i) {
    const double w = 1.0 / (1.0 + flags[i].dist * flags[i].dist);
    sum += (flags[i].pos - rel[i].rotated(h)) * w;
    wsum += w;
  }
  return sum / wsum;
}

/// Sum of squared, clipped normalized flag residuals: picks the best initial candidate.
double candidate_cost(std::span<const FlagObservation> flags, const Vec2& pos, double head,
                      const LocalizationParams& p) {
  double c = 0.0;
  for (const FlagObservation& f : flags) {
    const Vec2 d = f.pos - pos;
    const double er =
        (d.length() - f.dist) / (p.candidate_dist_sigma_base + p.candidate_dist_sigma_rate * f.dist);
    const double ea =
        Angle::normalize_rad(std::atan2(d.y, d.x) - head - f.dir * kDeg) / (p.candidate_dir_sigma * kDeg);
    c += std::min(er * er + ea * ea, p.candidate_cost_clip);
  }
  return c;
}

}  // namespace

std::optional<FlagObservation> flag_observation(const Landmark& lm, double dist, double dir, Side side) {
  if (lm.kind == LandmarkKind::Line) return std::nullopt;
  const double s = side == Side::Right ? -1.0 : 1.0;
  return FlagObservation{lm.pos * s, dist, dir};
}

std::optional<LineObservation> line_observation(const Landmark& lm, std::optional<double> dist, double dir,
                                                Side side) {
  if (lm.kind != LandmarkKind::Line) return std::nullopt;
  const double s = side == Side::Right ? -1.0 : 1.0;
  const bool vertical = lm.pos.y == 0.0;  // "l l"/"l r" sit at (+-52.5, 0), "l t"/"l b" at (0, +-34)
  return LineObservation{vertical, (vertical ? lm.pos.x : lm.pos.y) * s, dist, dir};
}

LandmarkObservations landmark_observations(const protocol::See& see, Side side) {
  LandmarkObservations out;
  for (const protocol::SeenObject& o : see.objects) {
    const protocol::ObjectName& n = o.name;
    if (n.out_of_view) continue;
    char kind = 0;
    switch (n.kind) {
      case protocol::ObjectKind::Flag: kind = 'f'; break;
      case protocol::ObjectKind::Goal: kind = 'g'; break;
      case protocol::ObjectKind::Line: kind = 'l'; break;
      default: continue;
    }
    const auto id = find_landmark(std::string(1, kind) + " " + n.id);  // "f c t", "g r", "l b"
    if (!id) continue;
    const Landmark& lm = landmark(*id);
    if (lm.kind == LandmarkKind::Line) {
      if (auto l = line_observation(lm, o.dist, o.dir, side)) out.lines.push_back(*l);
    } else if (o.dist) {
      if (auto f = flag_observation(lm, *o.dist, o.dir, side)) out.flags.push_back(*f);
    }
  }
  return out;
}

Expected<LocalizationResult> localize(const LocalizationInput& in, const LocalizationParams& params) {
  const auto flags = in.flags;
  if (!in.seed && flags.size() < 2 && (flags.empty() || in.lines.empty()))
    return unexpected(fmt::format("cannot localize without a seed from {} flag(s) and {} line(s)",
                                  flags.size(), in.lines.size()));
  if (flags.empty() && in.lines.empty() && !in.seed) return unexpected("no landmarks");

  // --- Initial guess: closed form from candidate head angles; each candidate's position is the
  // weighted mean of what every flag says, the cheapest consistent candidate wins.
  struct Candidate {
    double head;
    const LineObservation* line = nullptr;  ///< the line it came from, if any
    double normal = 0.0;                    ///< the line normal it assumed
  };
  std::vector<Candidate> heads;
  std::vector<Vec2> rel(flags.size());
  std::transform(flags.begin(), flags.end(), rel.begin(), relative);
  const Vec2 ref = in.seed ? in.seed->pos : Vec2{};
  for (const LineObservation& l : in.lines) {
    for (double sight : line_sights(l.dir)) {
      // The player's side of the line is unknown without a seed: try both normals.
      for (double n : {line_normal(l, ref), Angle::normalize_rad(line_normal(l, ref) + kPi)})
        heads.push_back({Angle::normalize_rad(n - sight), &l, n});
    }
  }
  if (flags.size() >= 2) {
    // The pair farthest apart in the head frame gives the best-conditioned angle.
    std::size_t bi = 0, bj = 1;
    double best = -1.0;
    for (std::size_t i = 0; i < flags.size(); ++i)
      for (std::size_t j = i + 1; j < flags.size(); ++j) {
        const double d = rel[i].dist(rel[j]);
        if (d > best && flags[i].pos.dist(flags[j].pos) > params.min_flag_pair_dist) best = d, bi = i, bj = j;
      }
    if (best > 0.0) {
      const Vec2 g = flags[bj].pos - flags[bi].pos;
      const Vec2 r = rel[bj] - rel[bi];
      heads.push_back({Angle::normalize_rad(std::atan2(g.y, g.x) - std::atan2(r.y, r.x))});
    }
  }
  if (in.seed) heads.push_back({in.seed->head.rad()});

  double pos[2] = {ref.x, ref.y};
  double head = heads.empty() ? 0.0 : heads.front().head;
  if (!flags.empty()) {
    double best = std::numeric_limits<double>::infinity();
    const Rect allowed = Pitch::field_with_margin();
    for (const Candidate& cand : heads) {
      const double h = cand.head;
      const Vec2 p = position_for_head(flags, rel, h);
      double c = candidate_cost(flags, p, h, params);
      // A line candidate must put the player on the side of the line its normal assumed, and
      // every pose must be where rcssserver keeps players.
      if (cand.line && std::fabs(Angle::normalize_rad(line_normal(*cand.line, p) - cand.normal)) >
                           params.line_normal_mismatch)
        c += params.candidate_penalty;
      if (!allowed.contains(p)) c += params.candidate_penalty;
      if (in.seed) {
        const double ep = p.dist(in.seed->pos) / std::max(in.seed->pos_sigma, 1e-3);
        const double eh =
            Angle::normalize_rad(h - in.seed->head.rad()) / (std::max(in.seed->head_sigma, 1e-3) * kDeg);
        c += ep * ep + eh * eh;
      }
      if (c < best) best = c, pos[0] = p.x, pos[1] = p.y, head = h;
    }
  }

  // --- Least squares.
  ceres::Problem::Options popt;
  popt.enable_fast_removal = false;
  ceres::Problem problem(popt);
  problem.AddParameterBlock(pos, 2);
  problem.AddParameterBlock(&head, 1, new ceres::AutoDiffManifold<AngleManifoldFunctor, 1, 1>);

  const Vec2 start{pos[0], pos[1]};
  const auto focus_distance = [&](const Vec2& target) {
    if (!in.focus_dist) return target.dist(start);  // focus point = the player
    const Vec2 fp = start + Vec2::polar(*in.focus_dist, Angle::rad(head) + Angle::deg(in.focus_dir));
    return target.dist(fp);
  };
  const double inv_sa = 1.0 / (params.dir_sigma * kDeg);
  std::vector<ceres::ResidualBlockId> blocks;  // lines and prior (the flags: flags_cost)
  std::vector<FlagTerm> terms;
  terms.reserve(flags.size());
  for (const FlagObservation& f : flags) {
    const double sd = flag_dist_sigma(f.dist, focus_distance(f.pos), params);
    terms.push_back(FlagTerm{f.pos.x, f.pos.y, f.dist, f.dir * kDeg, 1.0 / sd, inv_sa});
  }
  const FlagsCost* flags_cost = nullptr;
  if (!terms.empty()) {
    auto* c = new FlagsCost(std::move(terms), params.robust_k);
    flags_cost = c;
    problem.AddResidualBlock(c, nullptr, pos, &head);
  }
  LocalizationResult res;
  res.flags_used = static_cast<int>(flags.size());
  for (const LineObservation& l : in.lines) {
    const double n = line_normal(l, start);
    // Of the candidate sights, the one consistent with the start head.
    double sight = 0.0, best = std::numeric_limits<double>::infinity();
    for (double s : line_sights(l.dir)) {
      const double e = std::fabs(Angle::normalize_rad(n - s - head));
      if (e < best) best = e, sight = s;
    }
    if (best > params.max_line_head_error * kDeg)
      continue;  // inconsistent with the flags: wrong side guess or bad data
    ++res.lines_used;
    blocks.push_back(
        problem.AddResidualBlock(new ceres::AutoDiffCostFunction<LineDirResidual, 1, 1>(
                                     new LineDirResidual{Angle::normalize_rad(n - sight), inv_sa}),
                                 new ceres::HuberLoss(params.robust_k), &head));
    if (l.dist && std::fabs(sight) < params.max_line_sight * kDeg) {
      auto* c = new ceres::AutoDiffCostFunction<LineDistResidual, 1, 2, 1>(
          new LineDistResidual{l.vertical, l.coord, n, *l.dist, 1.0 / line_dist_sigma(*l.dist, params)});
      blocks.push_back(problem.AddResidualBlock(c, new ceres::HuberLoss(params.robust_k), pos, &head));
    }
  }
  if (in.seed) {
    blocks.push_back(problem.AddResidualBlock(
        new ceres::AutoDiffCostFunction<PriorResidual, 3, 2, 1>(new PriorResidual{
            in.seed->pos.x, in.seed->pos.y, in.seed->head.rad(), 1.0 / std::max(in.seed->pos_sigma, 1e-3),
            1.0 / (std::max(in.seed->head_sigma, 1e-3) * kDeg)}),
        nullptr, pos, &head));
  }
  if (flags.empty() && !in.seed) return unexpected("lines alone do not fix the position");

  ceres::Solver::Options opt;
  opt.linear_solver_type = ceres::DENSE_NORMAL_CHOLESKY;  // 3 unknowns: a 3x3 J^T J
  opt.max_num_iterations = params.max_iterations;
  opt.logging_type = ceres::SILENT;
  opt.minimizer_progress_to_stdout = false;
  opt.num_threads = 1;
  opt.function_tolerance = params.solver_tolerance;
  opt.parameter_tolerance = params.solver_tolerance;
  ceres::Solver::Summary summary;
  ceres::Solve(opt, &problem, &summary);
  if (!summary.IsSolutionUsable()) return unexpected("solver failed: " + summary.message);

  res.pos = {pos[0], pos[1]};
  res.head = Angle::rad(head);
  res.body = res.head - in.neck;
  res.iterations = static_cast<int>(summary.iterations.size());

  // Covariance ~ (J^T J)^-1 of the normalized residuals, without the robust loss; block by block
  // (Problem::Evaluate would build a second program and evaluator for it); the flags from their terms
  // directly. Outliers: flags whose squared normalized residual exceeds k^2.
  Eigen::Matrix3d jtj = Eigen::Matrix3d::Zero();
  if (flags_cost) {
    for (const FlagTerm& t : flags_cost->terms()) {
      double r[2], jp[4], jh[2];
      t.evaluate(pos, head, r, jp, jh);
      res.chi2 += r[0] * r[0] + r[1] * r[1];
      for (int row = 0; row < 2; ++row) {
        const Eigen::Vector3d g{jp[2 * row], jp[2 * row + 1], jh[row]};
        jtj += g * g.transpose();
      }
      if (r[0] * r[0] + r[1] * r[1] > params.robust_k * params.robust_k) ++res.outliers;
    }
  }
  for (std::size_t b = 0; b < blocks.size(); ++b) {
    const ceres::ResidualBlockId id = blocks[b];
    double r[3] = {0, 0, 0}, jp[3 * 2] = {}, jh[3] = {}, cost = 0.0;
    const bool on_pos = problem.GetCostFunctionForResidualBlock(id)->parameter_block_sizes().size() == 2;
    double* jac_on_pos[2] = {jp, jh};
    double* jac_on_head[1] = {jh};
    if (!problem.EvaluateResidualBlockAssumingParametersUnchanged(id, false, &cost, r,
                                                                  on_pos ? jac_on_pos : jac_on_head))
      continue;
    res.chi2 += 2.0 * cost;
    const int rows = problem.GetCostFunctionForResidualBlock(id)->num_residuals();
    for (int row = 0; row < rows; ++row) {
      const Eigen::Vector3d g = on_pos ? Eigen::Vector3d{jp[2 * row], jp[2 * row + 1], jh[row]}
                                       : Eigen::Vector3d{0.0, 0.0, jh[row]};
      jtj += g * g.transpose();
    }
  }
  const Eigen::Matrix3d cov = jtj.inverse();
  if (cov.allFinite()) {
    res.cov_xx = cov(0, 0), res.cov_xy = cov(0, 1), res.cov_yy = cov(1, 1);
    res.head_sigma = std::sqrt(std::max(cov(2, 2), 0.0)) / kDeg;
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> es(cov.topLeftCorner<2, 2>());
    res.pos_sigma = std::sqrt(std::max(es.eigenvalues().maxCoeff(), 0.0));
  }
  return res;
}

}  // namespace unison
