#pragma once
// Self-localization from one `see`: global position and head/body direction from the seen
// flags and lines, as a small nonlinear least-squares problem (Ceres) over (x, y, head), with
// the head angle on an angle manifold, residuals weighted by rcssserver's observation noise
// and a robust loss. Plain structs in, plain structs out: no message text, no Ceres types.
//
// Frame: the caller's frame, usually the team's own frame (a right-side player negates the
// pitch table's global landmark positions, see unison/model/pitch.hpp); x [m], y [m] down,
// angles as rcssserver's (positive = clockwise on the monitor, "negative = left").

#include <optional>
#include <span>
#include <vector>

#include "unison/base/expected.hpp"
#include "unison/base/ids.hpp"
#include "unison/geom/angle.hpp"
#include "unison/geom/vec2.hpp"
#include "unison/model/pitch.hpp"
#include "unison/protocol/server_messages.hpp"

namespace unison {

/// A flag or goal seen in a `see`: `((f p r t) 42.5 23)` -> pos of "f p r t", dist 42.5, dir 23.
struct FlagObservation {
  Vec2 pos;         ///< the landmark's known position [m, caller's frame]
  double dist = 0;  ///< observed distance [m]
  double dir = 0;   ///< observed direction relative to the head [deg]
};

/// A line seen in a `see`: `((l r) 97.5 90)`. rcssserver (visualsenderplayer.cpp sendLine) sends
/// dist = distance along the view centre line to where it crosses the line, and
/// dir = sight_angle -/+ 90 deg, where sight_angle = (direction of the line's normal pointing
/// away from the player) - (global head direction), |sight_angle| < 90.
struct LineObservation {
  bool vertical = true;        ///< a goal line (x = coord) or a touch line (y = coord)
  double coord = 0;            ///< x of a goal line or y of a touch line [m, caller's frame]
  std::optional<double> dist;  ///< [m]; absent in low-quality view
  double dir = 0;              ///< [deg]
};

/// A prior pose: the previous estimate moved forward by the motion model (core/sim).
struct PoseSeed {
  Vec2 pos;
  Angle head;               ///< global head direction
  double pos_sigma = 1.0;   ///< [m] 1-sigma uncertainty of pos (grows with cycles since the last fix)
  double head_sigma = 5.0;  ///< [deg] 1-sigma uncertainty of head
};

/// How the server perturbed the landmark distances (rcssserver 19 visualsenderplayer.cpp).
enum class DistNoise {
  FocusQuantize,  ///< protocol >= 18 without (gaussian_see): QuantizeObservation, half the log-quantization
                  ///< error of the distance and of the focus distance, then rounded to 0.1
  LogQuantize,    ///< protocol <= 17: Quantize(exp(Quantize(log(d + EPS), quantize_step_l)), 0.1)
  Gaussian,       ///< after (gaussian_see): N(d, d * land_dist_noise_rate + f * land_focus_dist_noise_rate)
};

struct LocalizationParams {
  DistNoise noise = DistNoise::FocusQuantize;
  double quantize_step_l = 0.01;                ///< server::quantize_step_l, log-distance step of landmarks
  double land_dist_noise_rate = 0.00125;        ///< player_type land_dist_noise_rate (Gaussian mode)
  double land_focus_dist_noise_rate = 0.00125;  ///< player_type land_focus_dist_noise_rate (Gaussian mode)
  double dir_sigma = 0.2887;     ///< [deg] directions are rounded to whole degrees: uniform +-0.5 -> 0.29
  double min_dist_sigma = 0.03;  ///< [m] floor of the distance noise (0.1 m rounding alone gives 0.029)
  double robust_k = 3.0;         ///< [sigmas] Huber loss: residuals beyond k sigmas count linearly
  double max_line_sight = 75.0;  ///< [deg] a line's distance is used only when |sight angle| is below this
  int max_iterations = 25;       ///< Levenberg–Marquardt iterations
  /// The closed-form start: a candidate pose costs each flag's squared error in units of
  /// candidate_dist_sigma_base + candidate_dist_sigma_rate * dist [m] and candidate_dir_sigma
  /// [deg], clipped to candidate_cost_clip [1] (one wrong flag does not decide).
  double candidate_dist_sigma_base = 0.05, candidate_dist_sigma_rate = 0.01;
  double candidate_dir_sigma = 0.5;
  double candidate_cost_clip = 100.0;
  /// [1] added to a candidate off the pitch (and its margin) or on the wrong side of its line.
  double candidate_penalty = 1e4;
  /// [rad] a line candidate is on the wrong side when its normal differs this much from the one
  /// it assumed (the two sides' normals differ by pi).
  double line_normal_mismatch = 1.0;
  double min_flag_pair_dist = 1.0;  ///< [m] a flag pair this close does not give the head angle
  /// [deg] a line whose direction disagrees this much with the start pose's head is dropped
  double max_line_head_error = 20.0;
  double solver_tolerance = 1e-10;  ///< [1] Ceres function and parameter tolerance
};

/// The per-see input. The landmark positions come from the pitch table (pitch.hpp).
struct LocalizationInput {
  std::span<const FlagObservation> flags;
  std::span<const LineObservation> lines;
  Angle neck;                    ///< head relative to body: sense_body (head_angle A)
  std::optional<PoseSeed> seed;  ///< none: closed-form start from the nearest line + flags
  /// sense_body (focus_point Dist Dir) of protocol >= 18: focus point relative to the head
  /// [m, deg]; used only for the noise weights (default: the focus point is the player itself).
  std::optional<double> focus_dist;
  double focus_dir = 0.0;
};

struct LocalizationResult {
  Vec2 pos;                                   ///< [m]
  Angle head;                                 ///< global head direction
  Angle body;                                 ///< global body direction = head - neck
  double cov_xx = 0, cov_xy = 0, cov_yy = 0;  ///< position covariance [m^2] (Gauss–Newton, J^T J inverse)
  double head_sigma = 0;                      ///< [deg] 1-sigma of head (and body)
  double pos_sigma = 0;  ///< [m] sqrt of the largest eigenvalue of the position covariance
  double chi2 = 0;       ///< sum of squared normalized residuals at the solution (without the loss)
  int flags_used = 0;    ///< flags that entered the problem
  int lines_used = 0;
  int outliers = 0;  ///< flag residual blocks beyond robust_k sigmas at the solution
  int iterations = 0;
};

/// The landmark as an observation in the caller's frame: `side` Right negates positions.
/// Returns nullopt for a line landmark.
std::optional<FlagObservation> flag_observation(const Landmark& lm, double dist, double dir,
                                                Side side = Side::Left);
/// nullopt unless `lm` is a line.
std::optional<LineObservation> line_observation(const Landmark& lm, std::optional<double> dist, double dir,
                                                Side side = Side::Left);

/// The flags, goals and lines of a (see ...) as observations in the caller's frame (`side` Right
/// negates positions); objects outside the view cone (capital names) and unknown names are skipped.
struct LandmarkObservations {
  std::vector<FlagObservation> flags;
  std::vector<LineObservation> lines;
};
LandmarkObservations landmark_observations(const protocol::See& see, Side side = Side::Left);

/// Localizes once. Fails (with a reason) when the landmarks cannot fix a pose: no seed and
/// fewer than two flags, or no seed, one flag and no line.
Expected<LocalizationResult> localize(const LocalizationInput& in, const LocalizationParams& params = {});

}  // namespace unison
