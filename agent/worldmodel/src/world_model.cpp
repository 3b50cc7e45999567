#include "unison/worldmodel/world_model.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>
#include <type_traits>
#include <variant>

#include "unison/base/rng.hpp"
#include "unison/model/pitch.hpp"
#include "unison/model/view.hpp"
#include "unison/sim/physics.hpp"

#include <Eigen/Dense>

namespace unison {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

// What a see reports, as rcssserver's visualsenderplayer.cpp rounds it.
constexpr double kSeenDistStep = 0.1;                 ///< [m] distances are rounded to 0.1 m
constexpr double kSeenDistRoundingVar = 0.01 / 12.0;  ///< [m^2] variance of that rounding: 0.1^2 / 12
constexpr double kDirStep = 1.0;                      ///< [deg] directions are rounded to whole degrees
constexpr double kDirChgStep = 0.1;                   ///< [deg/cycle] dir_chg steps
constexpr double kDistChgStep = 0.02;                 ///< [1] dist_chg = dist * Quantize(chg / dist, 0.02)
/// [m/cycle] (gaussian_see): dist_chg = Quantize(chg * dist / true dist, 0.01)
constexpr double kDistChgStepGaussian = 0.01;

constexpr double kMinVariance = 1e-8;  ///< [m^2, m^2/cycle^2] keeps the ball covariance invertible
/// [m] a measurement's sigma along a direction it does not inform
constexpr double kNoInformationSigma = 1e3;
constexpr int kSayDelayCycles = 1;    ///< a say is heard the cycle after it was said
constexpr int kMaxPlayerTypeId = 64;  ///< player_type ids beyond this are a bad message (rcssserver has 18)
/// Where the prediction puts a ball we do not know, so that our kick or tackle acts on nothing
/// while the command still acts on us (a tackle freezes us, hit or not): out of every reach.
constexpr Vec2 kOutOfReach{1e6, 1e6};

/// Half our view cone less `margin` [deg]. Our client speaks protocol 18+, always in synch_see
/// mode: that cone also for a replay's older protocol version (the one the model always assumed).
double view_half_inside(ViewWidth w, const ServerParams& sp, double margin) {
  return view_cone_deg(w, /*synch_see=*/true, sp.visible_angle) / 2.0 - margin;
}

// The ball filter: a Kalman filter on (px, py, vx, vy) with rcssserver's ball model
// (pos += vel + n, vel = decay * (vel + n), n the ball_rand noise), the full 4x4 covariance.
// The mean is moved by core/sim (the server's physics); these keep the covariance and fold the
// measurements in. Measurement noise is anisotropic: a seen distance is quantised (about +-5 %
// of it, log steps) while a direction is rounded to whole degrees (+-0.5 deg), so the radial
// error is ~6x the tangential one; successive sightings from other directions pin it down.
using Mat4 = Eigen::Matrix4d;
using Mat2 = Eigen::Matrix2d;

Mat4 cov_of(const BallEstimate& b) {
  return Eigen::Map<const Eigen::Matrix<double, 4, 4, Eigen::RowMajor>>(b.cov.data());
}
void set_cov(BallEstimate& b, Mat4 c) {
  c = 0.5 * (c + c.transpose());  // keep it symmetric against rounding
  for (int i = 0; i < 4; ++i)
    c(i, i) =
        std::clamp(c(i, i), kMinVariance,
                   i < 2 ? kUnknownPosSigma * kUnknownPosSigma : kUnknownBallVelSigma * kUnknownBallVelSigma);
  Eigen::Map<Eigen::Matrix<double, 4, 4, Eigen::RowMajor>>(b.cov.data()) = c;
  b.cov_pp = 0.5 * (c(0, 0) + c(1, 1));
  b.cov_pv = 0.5 * (c(0, 2) + c(1, 3));
  b.cov_vv = 0.5 * (c(2, 2) + c(3, 3));
  b.pos_sigma = std::sqrt(b.cov_pp);
  b.vel_sigma = std::sqrt(b.cov_vv);
}
/// Covariance of a noise with 1-sigma `radial` along unit direction `e` and `tangential` across it.
Mat2 polar_cov(const Vec2& e, double radial, double tangential) {
  Mat2 r;
  const double rr = radial * radial, tt = tangential * tangential;
  r << rr * e.x * e.x + tt * e.y * e.y, (rr - tt) * e.x * e.y, (rr - tt) * e.x * e.y,
      rr * e.y * e.y + tt * e.x * e.x;
  return r;
}
void ball_predict_cov(BallEstimate& b, double decay, double q_rand, double q_p, double q_v) {
  Mat4 f = Mat4::Identity();
  f(0, 2) = f(1, 3) = 1.0;
  f(2, 2) = f(3, 3) = decay;
  Mat4 q = Mat4::Zero();
  // ball_rand: the same noise n moves the position by n and the velocity by decay * n.
  for (int i = 0; i < 2; ++i) {
    q(i, i) = q_rand + q_p;
    q(i, i + 2) = q(i + 2, i) = decay * q_rand;
    q(i + 2, i + 2) = decay * decay * q_rand + q_v;
  }
  set_cov(b, f * cov_of(b) * f.transpose() + q);
}
/// Squared Mahalanobis distance of measurement z (covariance r) of the block `off` (0 position,
/// 2 velocity) against the estimate.
double ball_mahalanobis(const BallEstimate& b, int off, const Vec2& z, const Mat2& r) {
  const Vec2 x = off == 0 ? b.state.pos : b.state.vel;
  const Eigen::Vector2d nu(z.x - x.x, z.y - x.y);
  const Mat2 s = cov_of(b).block<2, 2>(off, off) + r;
  return nu.dot(s.ldlt().solve(nu));
}
/// Kalman update with a measurement of the position (off 0) or velocity (off 2) block.
void ball_update(BallEstimate& b, int off, const Vec2& z, const Mat2& r) {
  const Mat4 p = cov_of(b);
  const Eigen::Vector2d nu(z.x - (off == 0 ? b.state.pos.x : b.state.vel.x),
                           z.y - (off == 0 ? b.state.pos.y : b.state.vel.y));
  const Mat2 s = p.block<2, 2>(off, off) + r;
  const Eigen::Matrix<double, 4, 2> k = p.block<4, 2>(0, off) * s.inverse();
  const Eigen::Vector4d dx = k * nu;
  b.state.pos += Vec2{dx(0), dx(1)};
  b.state.vel += Vec2{dx(2), dx(3)};
  // Joseph form: stays positive definite with the large ratios of radial/tangential noise.
  Eigen::Matrix<double, 2, 4> h = Eigen::Matrix<double, 2, 4>::Zero();
  h(0, off) = h(1, off + 1) = 1.0;
  const Mat4 ikh = Mat4::Identity() - k * h;
  set_cov(b, ikh * p * ikh.transpose() + k * r * k.transpose());
}
void ball_reset(BallEstimate& b, const Vec2& z, const Mat2& r, const Vec2& v, const Mat2& rv) {
  b.state.pos = z;
  b.state.vel = v;
  b.state.accel = {};
  Mat4 c = Mat4::Zero();
  c.block<2, 2>(0, 0) = r;
  c.block<2, 2>(2, 2) = rv;
  set_cov(b, c);
}
Mat2 iso(double sigma) { return Mat2::Identity() * (sigma * sigma); }

/// The interval of true distances that rcssserver's quantisation (focus at the head, f == d:
/// observed = Quantize(exp(Quantize(log(d + EPS), q)), 0.1)) maps to the observed value `obs`.
std::optional<std::pair<double, double>> quantized_interval(double obs, double q) {
  if (obs <= 0.0 || q <= 0.0) return std::nullopt;
  constexpr double kEps = 1e-10;  // rcssserver's EPS
  const auto n0 = static_cast<long>(std::lround(std::log(obs) / q));
  std::optional<std::pair<double, double>> out;
  for (long n = n0 - 2; n <= n0 + 2; ++n) {
    const double dq = std::exp(static_cast<double>(n) * q);
    if (std::fabs(std::rint(dq / kSeenDistStep) * kSeenDistStep - obs) > 1e-6)
      continue;  // not obs as printed
    const double lo = std::exp((static_cast<double>(n) - 0.5) * q) - kEps;
    const double hi = std::exp((static_cast<double>(n) + 0.5) * q) - kEps;
    out = out ? std::pair{std::min(out->first, lo), std::max(out->second, hi)} : std::pair{lo, hi};
  }
  return out;
}
double normal_pdf(double x) { return std::exp(-0.5 * x * x) / std::sqrt(2.0 * std::numbers::pi); }
double normal_cdf(double x) { return 0.5 * std::erfc(-x / std::sqrt(2.0)); }
/// Mean and variance of N(mu, var) restricted to [lo, hi]; nullopt when (almost) no mass is there.
std::optional<std::pair<double, double>> truncated_normal(double mu, double var, double lo, double hi) {
  const double sd = std::sqrt(var);
  const double a = (lo - mu) / sd, b = (hi - mu) / sd;
  const double z = normal_cdf(b) - normal_cdf(a);
  if (z < 1e-6) return std::nullopt;
  const double pa = normal_pdf(a), pb = normal_pdf(b);
  const double m = mu + sd * (pa - pb) / z;
  const double aa = std::isfinite(a) ? a * pa : 0.0, bb = std::isfinite(b) ? b * pb : 0.0;
  const double v = var * (1.0 + (aa - bb) / z - ((pa - pb) / z) * ((pa - pb) / z));
  return std::pair{m, std::max(v, 1e-10)};
}

}  // namespace

WorldModel::WorldModel(WorldModelConfig config) : config_(std::move(config)) {
  types_.push_back(PlayerType::default_type(server_));
  self_.state.stamina = server_.stamina_max;
  self_.state.capacity = server_.stamina_capacity;
  Mat4 c = Mat4::Zero();
  constexpr double kPosVar = kUnknownPosSigma * kUnknownPosSigma;
  constexpr double kVelVar = kUnknownBallVelSigma * kUnknownBallVelSigma;
  c.diagonal() << kPosVar, kPosVar, kVelVar, kVelVar;
  set_cov(ball_, c);
}

void WorldModel::set_identity(Side side, Unum unum, bool goalie) {
  side_ = side;
  unum_ = unum;
  goalie_ = goalie;
  self_.state.id = PlayerId{side, unum};
  self_.state.goalie = goalie;
}

void WorldModel::set_player_type(const PlayerType& t) {
  if (t.id < 0 || t.id > kMaxPlayerTypeId) return;
  const auto idx = static_cast<std::size_t>(t.id);
  if (types_.size() <= idx) types_.resize(idx + 1, types_.front());
  types_[idx] = t;
}

void WorldModel::set_player_type_of(Unum unum, int type_id) {
  if (unum < 1 || unum > kMaxPlayers || type_id < 0 || static_cast<std::size_t>(type_id) >= types_.size())
    return;
  our_types_[static_cast<std::size_t>(unum)] = type_id;
  if (unum == unum_) self_.state.type_id = type_id;
}

const PlayerType& WorldModel::my_type() const {
  const auto id = static_cast<std::size_t>(std::max(0, self_.state.type_id));
  return id < types_.size() ? types_[id] : types_.front();
}

const std::optional<HeardTeammate>& WorldModel::heard(Unum unum) const {
  static_assert(std::is_same_v<decltype(heard_)::value_type, std::optional<HeardTeammate>>);
  const auto i = static_cast<std::size_t>(std::clamp(unum, 0, kMaxPlayers));
  return heard_[i];
}

std::optional<int> WorldModel::heard_age(Unum unum) const {
  const auto& h = heard(unum);
  return h ? std::optional<int>{time_ - h->time} : std::nullopt;
}

bool WorldModel::update(const protocol::ServerMessage& msg) {
  return std::visit(
      [this](const auto& m) -> bool {
        using T = std::decay_t<decltype(m)>;
        if constexpr (std::is_same_v<T, protocol::InitReply>) {
          on_init(m);
        } else if constexpr (std::is_same_v<T, protocol::ReconnectReply>) {
          side_ = m.side;
          self_.state.id.side = m.side;
          if (auto pm = play_mode_from_string(m.play_mode)) mode_ = *pm;
        } else if constexpr (std::is_same_v<T, protocol::ServerParamMsg>) {
          set_server_params(m.params);
        } else if constexpr (std::is_same_v<T, protocol::PlayerTypeMsg>) {
          set_player_type(m.type);
        } else if constexpr (std::is_same_v<T, protocol::SenseBody>) {
          on_sense_body(m);
        } else if constexpr (std::is_same_v<T, protocol::See>) {
          on_see(m);
        } else if constexpr (std::is_same_v<T, protocol::Hear>) {
          on_hear(m);
        } else if constexpr (std::is_same_v<T, protocol::Fullstate>) {
          on_fullstate(m);
        } else if constexpr (std::is_same_v<T, protocol::ChangePlayerType>) {
          if (!m.type) return false;  // an opponent's change: the type is not told
          set_player_type_of(m.unum, *m.type);
        } else if constexpr (std::is_same_v<T, protocol::Score>) {
          (side_ == Side::Right ? score_r_ : score_l_) = m.our;
          (side_ == Side::Right ? score_l_ : score_r_) = m.opp;
        } else {
          return false;
        }
        return true;
      },
      msg);
}

void WorldModel::on_init(const protocol::InitReply& init) {
  if (init.side) side_ = *init.side;
  if (init.unum) unum_ = *init.unum;
  set_identity(side_, unum_, goalie_);
  if (auto pm = play_mode_from_string(init.play_mode)) mode_ = *pm;
}

void WorldModel::on_commands_sent(const std::optional<BodyCommand>& body,
                                  const std::optional<TurnNeck>& neck) {
  last_body_ = body;
  last_neck_ = neck;
}

// ------------------------------------------------------------------------------------------ predict

void WorldModel::predict_step() {
  const sim::SimParams prm = sim_params();
  ZeroNoiseRng rng;
  sim::WorldState w;
  w.mode = mode_;
  w.time = time_;
  w.ball = ball_.state;
  w.ball.accel = {};
  PlayerState me = self_.state;
  me.id = PlayerId{side_, unum_};
  me.goalie = goalie_;
  if (static_cast<std::size_t>(me.type_id) >= types_.size()) me.type_id = 0;
  w.players.push_back(me);
  Vec2 own_kick{};  // velocity our own kick (or tackle) gave the ball, as core/sim models it
  if (last_body_) {
    // A kick of a ball we do not know acts on nothing: keep the estimate apart from it.
    if (!ball_.known) w.ball.pos = kOutOfReach;
    const Vec2 v_before = w.ball.vel;
    sim::apply_command(w, 0, *last_body_, prm, rng);
    if (std::holds_alternative<Kick>(*last_body_) || std::holds_alternative<Tackle>(*last_body_))
      own_kick = w.ball.vel + w.ball.accel - v_before;
  }
  if (last_neck_) sim::apply_command(w, 0, *last_neck_, prm);
  sim::advance(w, prm, rng);
  const Angle body_before = self_.state.body;
  const PlayerState& out = w.players.front();
  // Keep the sensor-owned fields; take the physics-owned ones from the step.
  self_.state.pos = out.pos;
  self_.state.vel = out.vel;
  self_.state.body = out.body;
  self_.state.neck = out.neck;
  self_.state.accel = {};
  self_.pos_sigma = std::min(kUnknownPosSigma, self_.pos_sigma + config_.self_pos_sigma_growth);
  // Turn noise: rcssserver scales the turn by (1 + U(-player_rand, player_rand)).
  const double turned = std::fabs((out.body - body_before).deg());
  if (turned > 0.0)
    self_.head_sigma = std::min(
        kUnknownDirSigma, self_.head_sigma + config_.self_head_sigma_growth + server_.player_rand * turned);
  if (ball_.known) {
    ball_.state = w.ball;
    ++ball_.pos_age;
    ++ball_.vel_age;
    ++ball_.heard_age;
    // Process noise: rcssserver's ball_rand adds U(-r|v|, r|v|) per axis to the velocity before
    // the move (variance (r|v|)^2/3); plus a little for what the model misses (collisions).
    const double rv = server_.ball_rand * ball_.state.vel.length() / server_.ball_decay;
    const double gp = config_.ball_pos_sigma_growth, gv = config_.ball_vel_sigma_growth;
    // A ball within reach of a tracked player (not us: our own kicks are simulated) may have
    // been kicked: its velocity is much less certain then.
    double q_kick = 0.0;
    for (const auto& p : players_)
      if (p.age <= config_.kick_track_max_age && p.pos.dist(ball_.state.pos) < config_.kick_reach)
        q_kick = config_.kick_vel_sigma;
    // Our own kick: kick_rand and the error of our relative ball position make its effect uncertain.
    const double own = own_kick.length() > 0.0
                           ? config_.own_kick_sigma_rate * own_kick.length() + config_.own_kick_sigma_base
                           : 0.0;
    // Either kick's velocity change moved the ball already in this step (rcssserver adds a kick's
    // acceleration before the move): noise entering before the move, as ball_rand does, which
    // correlates the position with the velocity so that the next sighting's displacement
    // corrects the velocity.
    const double q_kicks = q_kick * q_kick + own * own;
    if (config_.kick_noise_before_move)
      ball_predict_cov(ball_, server_.ball_decay, rv * rv / 3.0 + q_kicks, gp * gp, gv * gv);
    else
      ball_predict_cov(ball_, server_.ball_decay, rv * rv / 3.0, gp * gp, gv * gv + q_kicks);
    if (ball_.pos_age > config_.ball_forget_cycles) ball_.known = false;
  }
  const bool frozen = mode_ == PlayMode::BeforeKickOff;
  for (auto& p : players_) {
    if (!frozen) {
      p.pos += p.vel;
      p.vel *= types_.front().player_decay;
    }
    ++p.age;
    p.pos_sigma = std::min(kUnknownPosSigma, p.pos_sigma + config_.player_sigma_growth);
  }
  const auto before = players_.size();
  std::erase_if(players_, [&](const PlayerEstimate& p) { return p.age > config_.player_forget_cycles; });
  stats_.players_dropped += static_cast<int>(before - players_.size());
  last_body_.reset();
  last_neck_.reset();
}

// --------------------------------------------------------------------------------------- sense_body

void WorldModel::on_sense_body(const protocol::SenseBody& sb) {
  ++stats_.sense_bodies;
  if (time_ >= 0) {
    // One server step per sense_body; more if cycles were missed (the clock also stands still in
    // stoppages, when every step still sends a sense_body with the same time).
    const int steps = sb.time > time_ ? std::min(sb.time - time_, config_.max_predict_steps) : 1;
    for (int i = 0; i < steps; ++i) predict_step();
  }
  time_ = sb.time;
  update_self_from_sense_body(sb);
  last_sense_ = sb;
}

void WorldModel::update_self_from_sense_body(const protocol::SenseBody& sb) {
  PlayerState& s = self_.state;
  s.neck = Angle::deg(sb.head_angle);
  s.stamina = sb.stamina;
  s.effort = sb.effort;
  if (sb.stamina_capacity) s.capacity = *sb.stamina_capacity;
  self_.view_width = sb.view_width;
  self_.view_quality = sb.view_quality;
  self_.focus_dist = sb.focus_point_dist;
  self_.focus_dir = sb.focus_point_dir.value_or(0.0);
  self_.collided = sb.collision_ball || sb.collision_player || sb.collision_post;
  self_.tackle_expires = sb.tackle_expires;
  // Frozen by a tackle or a foul: core/sim then refuses the body commands, as the server does.
  s.tackle_cycles = sb.tackle_expires;
  s.foul_cycles = sb.foul_charged.value_or(0);
  self_.catch_count = sb.catch_count;
  self_.kick_count = sb.kick;
  // Measured velocity (speed dir is relative to the head). The step moved the player by its
  // velocity before the decay, so the position error of the predicted move is (v_meas - v_pred)/decay.
  const Vec2 v = Vec2::polar(sb.speed, self_.head() + Angle::deg(sb.speed_dir));
  const double decay = my_type().player_decay;
  if (decay > 0.0 && !self_.collided) s.pos += (v - s.vel) / decay;
  s.vel = v;
}

// ---------------------------------------------------------------------------------------------- see

Vec2 WorldModel::seen_to_global(double dist, double dir) const {
  return self_.state.pos + Vec2::polar(dist, self_.head() + Angle::deg(dir));
}

void WorldModel::on_see(const protocol::See& see) {
  ++stats_.sees;
  if (time_ < 0) time_ = see.time;
  localize_from_see(see);
  update_ball_from_see(see);
  update_players_from_see(see);
}

void WorldModel::localize_from_see(const protocol::See& see) {
  auto [flags, lines] = landmark_observations(see, side_);
  // Own frame of the localization: a right-side player's flags are named mirrored.
  const double s = side_sign();
  const Angle flip = side_ == Side::Right ? Angle::deg(180.0) : Angle{};
  LocalizationInput in;
  in.flags = flags;
  in.lines = lines;
  in.neck = self_.state.neck;
  in.focus_dist = self_.focus_dist;
  in.focus_dir = self_.focus_dir;
  if (self_.localized) {
    in.seed = PoseSeed{self_.state.pos * s, self_.head() + flip,
                       std::max(config_.seed_pos_sigma_min, self_.pos_sigma),
                       std::max(config_.seed_head_sigma_min, self_.head_sigma)};
  }
  LocalizationParams prm = config_.localization;
  prm.noise = config_.protocol_version >= 18
                  ? (config_.gaussian_see ? DistNoise::Gaussian : DistNoise::FocusQuantize)
                  : DistNoise::LogQuantize;
  prm.quantize_step_l = server_.quantize_step_l;
  prm.land_dist_noise_rate = my_type().land_dist_noise_rate;
  prm.land_focus_dist_noise_rate = my_type().land_focus_dist_noise_rate;
  auto r = localize(in, prm);
  // A seed far from the truth (teleported by a move, a collision, a wrong fix) shows as
  // residuals far beyond the noise: then solve again from the landmarks alone, keep the better.
  const auto inconsistent = [this](const LocalizationResult& x) {
    const int n = std::max(1, x.flags_used + x.lines_used);
    return x.outliers * config_.relocalize_outlier_ratio > x.flags_used ||
           x.chi2 / n > config_.relocalize_chi2_per_residual;
  };
  if (in.seed && (!r || inconsistent(*r))) {
    in.seed.reset();
    ++stats_.relocalizations;
    auto u = localize(in, prm);
    if (u && (!r || u->chi2 < r->chi2)) r = std::move(u);
  }
  if (!r) {
    ++stats_.localization_failures;
    return;
  }
  ++stats_.localizations;
  self_.state.pos = r->pos * s;
  self_.state.body = r->body + flip;
  self_.pos_sigma = std::max(config_.fix_pos_sigma_min, r->pos_sigma);
  self_.head_sigma = std::max(config_.fix_head_sigma_min, r->head_sigma);
  self_.localized = true;
  self_.last_fix = see.time;
  self_.fix_flags = r->flags_used;
  last_loc_ = *r;
  if (last_sense_) {  // the measured velocity, re-rotated with the better head direction
    self_.state.vel = Vec2::polar(last_sense_->speed, self_.head() + Angle::deg(last_sense_->speed_dir));
  }
}

void WorldModel::update_ball_from_see(const protocol::See& see) {
  const protocol::SeenObject* seen = nullptr;
  for (const auto& o : see.objects)
    if (o.name.kind == protocol::ObjectKind::Ball && o.dist) {
      seen = &o;
      break;
    }
  if (!seen) {
    // Not seen although the estimate is inside the view cone: the estimate is wrong.
    if (ball_.known) {
      const Vec2 rel = ball_.state.pos - self_.state.pos;
      const double ang = std::fabs((rel.dir() - self_.head()).deg());
      if (rel.length() < config_.unseen_ball_dist &&
          ang < view_half_inside(self_.view_width, server_, config_.view_edge_margin) && ball_.pos_age > 0) {
        const double var = config_.unseen_ball_pos_sigma * config_.unseen_ball_pos_sigma;
        Mat4 c = cov_of(ball_);
        c(0, 0) = std::max(c(0, 0), var);
        c(1, 1) = std::max(c(1, 1), var);
        set_cov(ball_, c);
        if (ball_.pos_age > config_.unseen_ball_forget_age) ball_.known = false;
      }
    }
    return;
  }
  const double d = *seen->dist;
  const Angle dir_g = self_.head() + Angle::deg(seen->dir);
  const Vec2 e = Vec2::polar(1.0, dir_g);
  const Vec2 meas = self_.state.pos + e * d;
  const double head_rad = self_.head_sigma * kDeg;
  // Radial noise of the seen distance (SPEC §1.3). Quantisation (protocol >= 18): the distance d
  // and the focus distance f (focus point -> ball) are each log-quantised (error ~U(+-5 %)), the
  // observation is d minus the mean of both errors, then rounded to 0.1 m. With the focus at the
  // head (f == d) both errors are the same one. Gaussian (v19 gaussian_see): sigma = d*r + f*rf.
  // Before v18 the focus is the head. The direction is rounded to whole degrees (+-0.5 deg).
  const bool gaussian = config_.protocol_version >= 19 && config_.gaussian_see;
  double radial = 0.0;
  {
    const Vec2 fp = self_.state.pos +
                    Vec2::polar(self_.focus_dist.value_or(0.0), self_.head() + Angle::deg(self_.focus_dir));
    const double f = config_.protocol_version >= 18 ? fp.dist(meas) : d;
    if (gaussian) {
      radial = d * my_type().dist_noise_rate + f * my_type().focus_dist_noise_rate;
    } else {
      const double q = server_.quantize_step;  // log step: relative error U(-q/2, q/2)
      const double var = std::fabs(f - d) < config_.focus_at_head_rel * d ? q * q * d * d / 12.0
                                                                          : q * q * (d * d + f * f) / 48.0;
      radial = std::sqrt(var + kSeenDistRoundingVar);
    }
  }
  const double tangential = std::hypot(d * kDirStep * kDeg / std::sqrt(12.0), d * head_rad);
  Mat2 r_pos = polar_cov(e, radial, tangential) + iso(self_.pos_sigma);
  // With the focus at the head the quantised distance says exactly which interval of true
  // distances it came from: the position update then uses that interval (a truncated normal),
  // which pins the distance down when the prediction straddles a quantisation boundary.
  std::optional<std::pair<double, double>> interval;
  if (!gaussian && (config_.protocol_version < 18 || self_.focus_dist.value_or(0.0) < 1e-6))
    interval = quantized_interval(d, server_.quantize_step);
  const auto position_update = [&] {
    if (interval) {
      const Vec2 rel = ball_.state.pos - self_.state.pos;
      const double mu = rel.dot(e);
      const Eigen::Vector2d ev(e.x, e.y);
      const double s_r = ev.dot(cov_of(ball_).block<2, 2>(0, 0) * ev) + self_.pos_sigma * self_.pos_sigma;
      const double lo = interval->first - self_.pos_sigma, hi = interval->second + self_.pos_sigma;
      if (const auto t = truncated_normal(mu, s_r, lo, hi);
          t && t->second < config_.interval_var_ratio * s_r) {
        // The equivalent Gaussian measurement: gives the truncated mean and variance.
        const double r_eff = 1.0 / (1.0 / t->second - 1.0 / s_r);
        const double z_eff = mu + (t->first - mu) * (s_r + r_eff) / s_r;
        ball_update(ball_, 0, self_.state.pos + e * z_eff,
                    polar_cov(e, std::sqrt(r_eff), tangential) + iso(self_.pos_sigma));
        return;
      }
      if (const auto t = truncated_normal(mu, s_r, lo, hi); t) {
        // The interval says nothing the prediction does not: only the direction informs.
        ball_update(ball_, 0, self_.state.pos + e * mu,
                    polar_cov(e, kNoInformationSigma, tangential) + iso(self_.pos_sigma));
        return;
      }
    }
    ball_update(ball_, 0, meas, r_pos);
  };
  std::optional<Vec2> vel_meas;
  Mat2 r_vel = iso(config_.ball_reset_vel_sigma);
  if (seen->dist_chg && seen->dir_chg) {
    // Relative motion in polar form: radial dist_chg [m/cycle], tangential dist*dir_chg [rad].
    // dist_chg = noisy_d * Quantize(chg/d, 0.02) (Gaussian: Quantize(chg*noisy_d/d, 0.01)),
    // dir_chg in 0.1 deg steps; both scaled by the distance error, plus our own speed's error.
    const Vec2 rel = e * *seen->dist_chg + Vec2{-e.y, e.x} * (d * *seen->dir_chg * kDeg);
    vel_meas = rel + self_.state.vel;
    const double rel_d = radial / std::max(d, kSeenDistStep);  // relative distance error
    const double r_rad =
        std::hypot(gaussian ? kDistChgStepGaussian / std::sqrt(12.0) : d * kDistChgStep / std::sqrt(12.0),
                   *seen->dist_chg * rel_d);
    const double r_tan =
        std::hypot(d * kDirChgStep * kDeg / std::sqrt(12.0), rel.length() * (rel_d + head_rad));
    // Our own velocity: the speed's error and its direction's (rounded to whole degrees, +-0.5).
    const double own =
        std::hypot(config_.self_vel_sigma, self_.state.vel.length() * (head_rad + 0.5 * kDirStep * kDeg));
    r_vel = polar_cov(e, r_rad, r_tan) + iso(own);
  }
  // Cycles predicted since the last information, seen or heard (0: several sees a cycle): a
  // kick can only have happened since then.
  const int k = config_.soft_reset_after_heard ? ball_.info_age() : ball_.pos_age;
  bool consistent = ball_.known;
  // A player seen next to the ball with the kick (or tackle) marker kicked it in the last step:
  // treat the sighting like an inconsistent one (the velocity changed by an unknown amount).
  bool seen_kick = false;
  for (const auto& o : see.objects)
    if (o.name.kind == protocol::ObjectKind::Player && o.dist && (o.kick || o.tackle) &&
        seen_to_global(*o.dist, o.dir).dist(meas) <
            config_.seen_kicker_dist + config_.seen_kicker_dist_rate * d)
      seen_kick = true;
  if (seen_kick && k >= 1) consistent = false;
  if (consistent) {
    // A sighting far from the prediction means a kick, a collision or a wrong estimate.
    const double m_pos = ball_mahalanobis(ball_, 0, meas, r_pos);
    const double m_vel = vel_meas ? ball_mahalanobis(ball_, 2, *vel_meas, r_vel) : 0.0;
    consistent = m_pos < config_.ball_gate_chi2 && m_vel < config_.ball_gate_chi2;
  }
  if (consistent) {
    position_update();
    if (vel_meas) ball_update(ball_, 2, *vel_meas, r_vel);
  } else {
    if (ball_.known) ++ball_.resets;
    // Kicked (or bounced) since the last sighting k cycles ago. Taken as kicked right after
    // it: an unknown velocity change n entered the move of the first predicted step, which
    // moved the ball by sum_k * n since and left decay^k * n in its velocity. Adding that to the
    // covariance and updating keeps what the earlier sightings say about where it started, so
    // the velocity comes out of the displacement with its proper weight (and correlation).
    // (With a kick marker seen the kick was in the last step: kick_steps 1.)
    const int kick_steps = seen_kick ? 1 : k;
    const double dec = server_.ball_decay;
    const double sum = kick_steps >= 1 ? (1.0 - std::pow(dec, kick_steps)) / (1.0 - dec) : 0.0;
    const double sum_all = k >= 1 ? (1.0 - std::pow(dec, k)) / (1.0 - dec) : 0.0;
    const bool soft = ball_.known && (config_.soft_reset_after_heard || !ball_.from_heard) && k >= 1 &&
                      k <= config_.soft_reset_max_cycles &&
                      meas.dist(ball_.state.pos) <= server_.ball_speed_max * sum_all +
                                                        config_.soft_reset_sigmas * std::sqrt(r_pos.trace());
    if (soft) {
      const double kv = config_.kick_reset_sigma * config_.kick_reset_sigma;
      const double dk = std::pow(dec, kick_steps);
      Mat4 c = cov_of(ball_);
      for (int i = 0; i < 2; ++i) {
        c(i, i) += kv * sum * sum;
        c(i, i + 2) += kv * sum * dk;
        c(i + 2, i) += kv * sum * dk;
        c(i + 2, i + 2) += kv * dk * dk;
      }
      set_cov(ball_, c);
      position_update();
      if (vel_meas) ball_update(ball_, 2, *vel_meas, r_vel);
    } else {
      // Lost, or placed elsewhere: restart from this sighting.
      ball_reset(ball_, meas, r_pos, vel_meas.value_or(Vec2{}),
                 vel_meas ? r_vel : iso(config_.ball_reset_vel_sigma));
    }
  }
  ball_.state.accel = {};
  ball_.known = true;
  ball_.pos_age = 0;
  if (vel_meas && seen->dist_chg) ball_.vel_age = 0;
  ball_.seen_time = see.time;
  ball_.seen_dist = d;
  ball_.from_heard = false;
}

void WorldModel::update_players_from_see(const protocol::See& see) {
  std::vector<bool> matched(players_.size(), false);
  for (const auto& o : see.objects) {
    if (o.name.kind != protocol::ObjectKind::Player || !o.dist) continue;
    PlayerEstimate obs;
    obs.pos = seen_to_global(*o.dist, o.dir);
    if (o.name.team) obs.side = *o.name.team == team_name_ ? side_ : opposite(side_);
    obs.unum = o.name.unum;
    obs.goalie = o.name.goalie;
    if (o.body) obs.body = self_.head() + Angle::deg(*o.body);
    if (o.dist_chg && o.dir_chg) {
      const Angle a = self_.head() + Angle::deg(o.dir);
      obs.vel = Vec2::polar(*o.dist_chg, a) + Vec2::polar(*o.dist * *o.dir_chg * kDeg, a + Angle::deg(90.0)) +
                self_.state.vel;
    }
    obs.kicking = o.kick;
    obs.tackling = o.tackle;
    obs.pos_sigma =
        config_.player_seen_sigma_rate * *o.dist + config_.player_seen_sigma_base + self_.pos_sigma;
    obs.last_seen = see.time;
    // Association: the same identity first, else the nearest compatible track inside the gate.
    std::optional<std::size_t> best;
    if (obs.side != Side::Neutral && obs.unum) {
      for (std::size_t i = 0; i < players_.size(); ++i)
        if (!matched[i] && players_[i].side == obs.side && players_[i].unum == obs.unum) best = i;
    }
    if (!best) {
      std::optional<double> best_d;
      for (std::size_t i = 0; i < players_.size(); ++i) {
        const auto& p = players_[i];
        if (matched[i]) continue;
        if (obs.side != Side::Neutral && p.side != Side::Neutral && p.side != obs.side) continue;
        if (obs.unum && p.unum && *p.unum != *obs.unum) continue;
        const double dd = p.pos.dist(obs.pos);
        const double gate = config_.player_gate + config_.player_gate_growth * p.age +
                            config_.player_gate_dist_rate * *o.dist;
        if (dd < gate && (!best_d || dd < *best_d)) best_d = dd, best = i;
      }
    }
    if (best) {
      PlayerEstimate& p = players_[*best];
      const auto old_side = p.side;
      const auto old_unum = p.unum;
      const bool old_goalie = p.goalie;
      const Vec2 old_pos = p.pos;
      const int old_age = p.age;
      p = obs;
      if (obs.side == Side::Neutral) p.side = old_side;
      if (!obs.unum) p.unum = old_unum;
      p.goalie = obs.goalie || old_goalie;
      if (!o.dist_chg && old_age >= 1 && old_age <= config_.player_vel_max_age)
        p.vel = (obs.pos - old_pos) * (config_.player_vel_gain / old_age);
      matched[*best] = true;
    } else {
      players_.push_back(obs);
      matched.push_back(true);
      ++stats_.players_created;
    }
  }
  drop_unseen_in_view(matched);
}

void WorldModel::drop_unseen_in_view(const std::vector<bool>& matched) {
  const double half = view_half_inside(self_.view_width, server_, config_.view_edge_margin);
  std::vector<PlayerEstimate> kept;
  kept.reserve(players_.size());
  for (std::size_t i = 0; i < players_.size(); ++i) {
    const auto& p = players_[i];
    if (!matched[i]) {
      const Vec2 rel = p.pos - self_.state.pos;
      const double ang = std::fabs((rel.dir() - self_.head()).deg());
      const bool in_view =
          rel.length() < config_.unseen_drop_dist && ang < half && p.pos_sigma < rel.length();
      if (in_view || rel.length() < server_.visible_distance - config_.visible_distance_margin) {
        ++stats_.players_dropped;
        continue;
      }
    }
    kept.push_back(p);
  }
  // An identified track makes an anonymous one next to it a duplicate.
  std::vector<PlayerEstimate> out;
  for (std::size_t i = 0; i < kept.size(); ++i) {
    const auto& p = kept[i];
    bool dup = false;
    if (!p.unum && p.age > 0) {
      for (const auto& q : kept)
        if (&q != &p && q.unum && q.age == 0 && (p.side == Side::Neutral || q.side == p.side) &&
            q.pos.dist(p.pos) < config_.duplicate_dist + config_.player_gate_growth * p.age)
          dup = true;
    }
    if (dup)
      ++stats_.players_dropped;
    else
      out.push_back(p);
  }
  players_ = std::move(out);
}

// --------------------------------------------------------------------------------------------- hear

void WorldModel::set_play_mode(PlayMode m) {
  const PlayMode before = mode_;
  mode_ = m;
  if (!config_.ball_stops_with_play || m == before || m == PlayMode::PlayOn) return;
  // rcssserver's referee places the ball at rest for every stoppage (at the kick-off spot, the
  // corner or goal-kick spot, on the touch line where it went out; elsewhere where it is).
  const bool kick_off = m == PlayMode::KickOffLeft || m == PlayMode::KickOffRight;
  if (!ball_.known && !kick_off) return;
  Vec2 pos = ball_.state.pos;
  double sigma = ball_.pos_sigma;
  if (kick_off) {
    pos = {0.0, 0.0};
    sigma = config_.placed_ball_sigma;
  } else if (m == PlayMode::CornerKickLeft || m == PlayMode::CornerKickRight) {
    pos = Pitch::corner_kick_spot(pos, server_.ckick_margin);
  } else if (m == PlayMode::GoalKickLeft || m == PlayMode::GoalKickRight) {
    pos = Pitch::goal_kick_spot(pos);
  } else if (m != PlayMode::AfterGoalLeft && m != PlayMode::AfterGoalRight) {
    pos = Pitch::field().clamp(pos);
    if (m == PlayMode::KickInLeft || m == PlayMode::KickInRight)
      pos.y = (pos.y < 0 ? -1.0 : 1.0) * Pitch::kHalfWidth;
  }
  ball_reset(ball_, pos, iso(sigma), Vec2{}, iso(config_.placed_ball_vel_sigma));
  ball_.known = true;
}

void WorldModel::on_hear(const protocol::Hear& hear) {
  ++stats_.hears;
  using From = protocol::Hear::From;
  if (hear.from == From::Referee && hear.message) {
    const std::string& m = *hear.message;
    if (auto pm = play_mode_from_string(m)) {
      set_play_mode(*pm);
    } else if (m.rfind("goal_l_", 0) == 0 || m.rfind("goal_r_", 0) == 0) {
      const bool left = m[5] == 'l';
      int n = 0;
      for (char c : m.substr(7))
        if (c >= '0' && c <= '9') n = n * 10 + (c - '0');
      (left ? score_l_ : score_r_) = n;
      set_play_mode(left ? PlayMode::AfterGoalLeft : PlayMode::AfterGoalRight);
    } else if (m == "half_time" || m == "time_extended") {
      mode_ = PlayMode::BeforeKickOff;
    } else if (m == "time_up" || m == "time_up_without_a_team") {
      mode_ = PlayMode::TimeOver;
    }
    return;
  }
  if (hear.from == From::Teammate && hear.unum && hear.message && *hear.unum >= 1 &&
      *hear.unum <= kMaxPlayers) {
    HeardTeammate h;
    h.unum = *hear.unum;
    h.time = hear.time;
    h.dir = hear.dir;
    h.text = *hear.message;
    h.say = decode_say(h.text);
    if (h.say) {
      ++stats_.heard_says;
      // The speaker said it last cycle: move its ball one step to now. Use it only when our own
      // sighting is older.
      if (h.say->ball) {
        // The speaker saw the ball last cycle from sender_pos: its error grows with that
        // distance (plus the message's 0.2 m / 0.1 m/cycle grid). Fused like a sighting.
        BallState b{*h.say->ball, h.say->ball_vel.value_or(Vec2{}), {}};
        ZeroNoiseRng rng;
        sim::move_ball(b, server_, rng);
        const double d = h.say->sender_pos.dist(*h.say->ball);
        const double sig = config_.heard_pos_sigma_base + config_.heard_pos_sigma_rate * d;
        const double vsig = config_.heard_vel_sigma_base + config_.heard_vel_sigma_rate * d;
        // A speaker at the ball is its kicker (or holder): it says the ball its own kick sends
        // (coordination::ball_after_own_kick), which no sighting of ours can know yet.
        const bool at_ball = d < config_.kick_reach;
        const double own_d = self_.state.pos.dist(ball_.state.pos);
        // Weaker evidence than our own sighting: fused when consistent; it replaces our
        // estimate only when that is less certain (the speaker saw a kick we did not).
        bool better = !ball_.known || ball_.pos_sigma > sig;
        // A speaker much nearer the ball than we are sees it better than our variance says (our
        // far sightings' quantised distances are not Gaussian): its ball replaces ours then.
        if (config_.heard_nearer_factor > 0.0 && d * config_.heard_nearer_factor < own_d) better = true;
        // Inconsistent with a sighting of ours as recent as the speaker's (both saw the ball last
        // cycle): one of us missed a kick. Ours stands when we measured the velocity ourselves
        // then (dist_chg) or are the nearer observer; the speaker's stale belief must not
        // overwrite a kick we saw (the speaker learns of it only from its next sighting).
        if (config_.heard_defers_to_own && ball_.known && !at_ball && ball_.pos_age <= 1 &&
            !ball_.from_heard && (ball_.vel_age <= 1 || own_d <= d))
          better = false;
        const bool consistent = ball_.known &&
                                ball_mahalanobis(ball_, 0, b.pos, iso(sig)) < config_.ball_gate_chi2 &&
                                ball_mahalanobis(ball_, 2, b.vel, iso(vsig)) < config_.ball_gate_chi2;
        if (consistent) {
          ball_update(ball_, 0, b.pos, iso(sig));
          ball_update(ball_, 2, b.vel, iso(vsig));
        } else if (better) {
          ball_reset(ball_, b.pos, iso(sig), b.vel, iso(vsig));
          ball_.known = true;
          ball_.from_heard = true;
        }
        // The speaker saw it one cycle ago; pos_age stays the age of our own sighting.
        if (consistent || better) ball_.heard_age = std::min(ball_.heard_age, kSayDelayCycles);
      }
      // The speaker's own position updates its track when ours is older.
      PlayerEstimate* track = nullptr;
      for (auto& p : players_)
        if (p.side == side_ && p.unum == h.unum) track = &p;
      const bool created = !track;
      if (created) {
        players_.push_back(PlayerEstimate{});
        track = &players_.back();
        track->side = side_;
        track->unum = h.unum;
        ++stats_.players_created;
      }
      if (created || track->age >= kSayDelayCycles) {
        track->pos = h.say->sender_pos;
        track->vel = {};
        track->age = kSayDelayCycles;
        track->pos_sigma = config_.heard_player_sigma;
        track->heard = true;
      }
    }
    heard_[static_cast<std::size_t>(h.unum)] = std::move(h);
  }
}

void WorldModel::on_fullstate(const protocol::Fullstate& fs) {
  ++stats_.fullstates;
  truth_ = fs;
}

}  // namespace unison
