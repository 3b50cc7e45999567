#include "unison/worldmodel/world_model.hpp"

#include <algorithm>
#include <cmath>
#include <string>
#include <type_traits>
#include <variant>

#include "unison/base/rng.hpp"
#include "unison/model/pitch.hpp"
#include "unison/sim/physics.hpp"

namespace unison {
namespace {

constexpr double kDeg = 3.14159265358979323846 / 180.0;

/// Half of the view cone of a synch_see (protocol >= 18) player [deg]: narrow 60, normal 120, wide 180.
double view_half_angle(ViewWidth w) {
  switch (w) {
    case ViewWidth::Narrow: return 30.0;
    case ViewWidth::Normal: return 60.0;
    case ViewWidth::Wide: return 90.0;
  }
  return 60.0;
}

// The ball filter: a constant-velocity Kalman filter with rcssserver's decay, the same isotropic
// 2x2 covariance (position, velocity) for both axes. The mean is moved by core/sim; these keep
// the covariance and fold the measurements in.
void ball_sync(BallEstimate& b) {
  b.pos_sigma = std::sqrt(std::max(0.0, b.cov_pp));
  b.vel_sigma = std::sqrt(std::max(0.0, b.cov_vv));
}
void ball_predict_cov(BallEstimate& b, double decay, double q_p, double q_v) {
  const double pp = b.cov_pp + 2.0 * b.cov_pv + b.cov_vv + q_p;
  const double pv = decay * (b.cov_pv + b.cov_vv);
  const double vv = decay * decay * b.cov_vv + q_v;
  b.cov_pp = std::min(pp, 1e4);
  b.cov_pv = pv;
  b.cov_vv = std::min(vv, 100.0);
  ball_sync(b);
}
/// Position measurement z with variance r; false (nothing changed) when beyond the gate.
bool ball_update_pos(BallEstimate& b, const Vec2& z, double r, double gate_sigmas) {
  const double s = b.cov_pp + r;
  const Vec2 innov = z - b.state.pos;
  if (innov.length() > gate_sigmas * std::sqrt(s) + 0.3) return false;
  const double kp = b.cov_pp / s, kv = b.cov_pv / s;
  b.state.pos += innov * kp;
  b.state.vel += innov * kv;
  const double pp = b.cov_pp - b.cov_pp * b.cov_pp / s;
  const double pv = b.cov_pv - b.cov_pp * b.cov_pv / s;
  const double vv = b.cov_vv - b.cov_pv * b.cov_pv / s;
  b.cov_pp = pp, b.cov_pv = pv, b.cov_vv = vv;
  ball_sync(b);
  return true;
}
/// Velocity measurement zv with variance rv; false when beyond the gate.
bool ball_update_vel(BallEstimate& b, const Vec2& zv, double rv, double gate_sigmas) {
  const double s = b.cov_vv + rv;
  const Vec2 innov = zv - b.state.vel;
  if (innov.length() > gate_sigmas * std::sqrt(s) + 0.1) return false;
  const double kp = b.cov_pv / s, kv = b.cov_vv / s;
  b.state.pos += innov * kp;
  b.state.vel += innov * kv;
  const double pp = b.cov_pp - b.cov_pv * b.cov_pv / s;
  const double pv = b.cov_pv - b.cov_pv * b.cov_vv / s;
  const double vv = b.cov_vv - b.cov_vv * b.cov_vv / s;
  b.cov_pp = pp, b.cov_pv = pv, b.cov_vv = vv;
  ball_sync(b);
  return true;
}
void ball_reset(BallEstimate& b, const Vec2& z, double r, const Vec2& v, double rv) {
  b.state.pos = z;
  b.state.vel = v;
  b.state.accel = {};
  b.cov_pp = r, b.cov_pv = 0.0, b.cov_vv = rv;
  ball_sync(b);
}

}  // namespace

WorldModel::WorldModel(WorldModelConfig config) : config_(std::move(config)) {
  types_.push_back(PlayerType::default_type(server_));
  self_.state.stamina = server_.stamina_max;
  self_.state.capacity = server_.stamina_capacity;
}

void WorldModel::set_identity(Side side, Unum unum, bool goalie) {
  side_ = side;
  unum_ = unum;
  goalie_ = goalie;
  self_.state.id = PlayerId{side, unum};
  self_.state.goalie = goalie;
}

void WorldModel::set_player_type(const PlayerType& t) {
  if (t.id < 0 || t.id > 64) return;
  const auto idx = static_cast<std::size_t>(t.id);
  if (types_.size() <= idx) types_.resize(idx + 1, types_.front());
  types_[idx] = t;
}

void WorldModel::set_player_type_of(Unum unum, int type_id) {
  if (unum < 1 || unum > kMaxPlayers || type_id < 0 || static_cast<std::size_t>(type_id) >= types_.size()) return;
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

int WorldModel::heard_age(Unum unum) const {
  const auto& h = heard(unum);
  return h ? time_ - h->time : 100000;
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

void WorldModel::on_commands_sent(const std::optional<BodyCommand>& body, const std::optional<TurnNeck>& neck) {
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
  if (last_body_) {
    // A kick of a ball we do not know acts on nothing: keep the estimate apart from it.
    if (!ball_.known) w.ball.pos = Vec2{1e6, 1e6};
    sim::apply_command(w, 0, *last_body_, prm, rng);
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
  self_.pos_sigma = std::min(100.0, self_.pos_sigma + config_.self_pos_sigma_growth);
  // Turn noise: rcssserver scales the turn by (1 + U(-player_rand, player_rand)).
  const double turned = std::fabs((out.body - body_before).deg());
  if (turned > 0.0)
    self_.head_sigma =
        std::min(180.0, self_.head_sigma + config_.self_head_sigma_growth + server_.player_rand * turned);
  if (ball_.known) {
    ball_.state = w.ball;
    ++ball_.pos_age;
    ++ball_.vel_age;
    // Process noise: rcssserver's ball_rand moves it by up to ball_rand*|v| in any direction
    // (variance (r|v|)^2/2 per axis for a uniform radius), plus unmodelled kicks of others.
    const double rv = server_.ball_rand * ball_.state.vel.length();
    const double gp = config_.ball_pos_sigma_growth, gv = config_.ball_vel_sigma_growth;
    // A ball within reach of a tracked player (not us: our own kicks are simulated) may have
    // been kicked: its velocity is much less certain then.
    double q_kick = 0.0;
    for (const auto& p : players_)
      if (p.age <= 3 && p.pos.dist(ball_.state.pos) < config_.kick_reach) q_kick = config_.kick_vel_sigma;
    ball_predict_cov(ball_, server_.ball_decay, gp * gp + rv * rv / 2.0,
                     gv * gv + rv * rv / 2.0 + q_kick * q_kick);
    if (ball_.pos_age > config_.ball_forget_cycles) ball_.known = false;
  }
  const bool frozen = mode_ == PlayMode::BeforeKickOff;
  for (auto& p : players_) {
    if (!frozen) {
      p.pos += p.vel;
      p.vel *= types_.front().player_decay;
    }
    ++p.age;
    p.pos_sigma = std::min(100.0, p.pos_sigma + 0.4);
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
    const int steps = sb.time > time_ ? std::min(sb.time - time_, 10) : 1;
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
    in.seed = PoseSeed{self_.state.pos * s, self_.head() + flip, std::max(0.05, self_.pos_sigma),
                       std::max(1.0, self_.head_sigma)};
  }
  LocalizationParams prm = config_.localization;
  prm.noise = config_.protocol_version >= 18 ? (config_.gaussian_see ? DistNoise::Gaussian : DistNoise::FocusQuantize)
                                             : DistNoise::LogQuantize;
  prm.quantize_step_l = server_.quantize_step_l;
  prm.land_dist_noise_rate = my_type().land_dist_noise_rate;
  prm.land_focus_dist_noise_rate = my_type().land_focus_dist_noise_rate;
  auto r = localize(in, prm);
  // A seed far from the truth (teleported by a move, a collision, a wrong fix) shows as
  // residuals far beyond the noise: then solve again from the landmarks alone, keep the better.
  const auto inconsistent = [](const LocalizationResult& x) {
    const int n = std::max(1, x.flags_used + x.lines_used);
    return x.outliers * 3 > x.flags_used || x.chi2 / n > 9.0;
  };
  if (in.seed && (!r || inconsistent(*r))) {
    in.seed.reset();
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
  self_.pos_sigma = std::max(0.02, r->pos_sigma);
  self_.head_sigma = std::max(0.2, r->head_sigma);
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
      if (rel.length() < 30.0 && ang < view_half_angle(self_.view_width) - 5.0 && ball_.pos_age > 0) {
        ball_.cov_pp = std::max(ball_.cov_pp, 25.0);
        ball_sync(ball_);
        if (ball_.pos_age > 3) ball_.known = false;
      }
    }
    return;
  }
  const double d = *seen->dist;
  const Vec2 meas = seen_to_global(d, seen->dir);
  const double head_err = self_.head_sigma * kDeg * d;
  // Distance quantization (about +-5 % of the distance in log steps of 0.1, halved by the v18
  // focus model) and rounding of the direction to whole degrees, plus our own pose error.
  const double dist_noise = 0.03 * d + 0.03;
  const double meas_sigma =
      std::sqrt(dist_noise * dist_noise + (0.005 * d) * (0.005 * d) + self_.pos_sigma * self_.pos_sigma +
                head_err * head_err);
  std::optional<Vec2> vel_meas;
  double vel_sigma = 1.0;
  if (seen->dist_chg && seen->dir_chg) {
    // Relative motion in polar form: radial dist_chg [m/cycle], tangential dist*dir_chg [rad].
    const Angle a = self_.head() + Angle::deg(seen->dir);
    const Vec2 rel = Vec2::polar(*seen->dist_chg, a) + Vec2::polar(d * *seen->dir_chg * kDeg, a + Angle::deg(90.0));
    vel_meas = rel + self_.state.vel;
    vel_sigma = 0.006 * d + 0.02;
  } else if (d < 20.0 && ball_.known && ball_.seen_time >= 0 && see.time - ball_.seen_time >= 1 && see.time - ball_.seen_time <= 3 &&
             !ball_.from_heard && ball_.pos_age == see.time - ball_.seen_time) {
    // No velocity in the view (far ball): from two sightings k cycles apart and the decay model.
    const int k = see.time - ball_.seen_time;
    const double dec = server_.ball_decay;
    const double sum = (1.0 - std::pow(dec, k)) / (1.0 - dec);
    // The predicted position already includes the old velocity; the innovation adds to it.
    const Vec2 innov = meas - ball_.state.pos;
    vel_meas = ball_.state.vel + innov * (std::pow(dec, k) / sum);
    vel_sigma = 1.4 * meas_sigma / sum;
  }
  // A measured velocity far from the prediction means a kick: restart from this sighting.
  const bool kicked = ball_.known && vel_meas &&
                      vel_meas->dist(ball_.state.vel) > 3.0 * std::sqrt(ball_.cov_vv + vel_sigma * vel_sigma) + 0.1;
  const bool fused = ball_.known && !kicked && ball_update_pos(ball_, meas, meas_sigma * meas_sigma, 3.0);
  if (!fused) {
    // Someone kicked it (or we lost it): restart from this sighting. Without a measured
    // velocity, a ball that moved since an earlier sighting gets the velocity of that move.
    if (!vel_meas && ball_.known && ball_.pos_age <= 3) {
      const int k = std::max(1, ball_.pos_age);
      const double dec = server_.ball_decay;
      const Vec2 start = ball_.state.pos - ball_.state.vel * ((1.0 - std::pow(dec, k)) / (1.0 - dec) / std::pow(dec, k));
      const Vec2 v = (meas - start) * (std::pow(dec, k) * (1.0 - dec) / (1.0 - std::pow(dec, k)));
      if (v.length() <= server_.ball_speed_max * dec) {  // else it was placed, not kicked
        vel_meas = v;
        vel_sigma = 1.0;
      }
    }
    ball_reset(ball_, meas, meas_sigma * meas_sigma, vel_meas.value_or(Vec2{}),
               vel_meas ? vel_sigma * vel_sigma : 1.0);
  } else if (vel_meas && !ball_update_vel(ball_, *vel_meas, vel_sigma * vel_sigma, 3.0)) {
    // The velocity changed beyond the noise (a kick): take the measured one.
    ball_.state.vel = *vel_meas;
    ball_.cov_pv = 0.0;
    ball_.cov_vv = vel_sigma * vel_sigma;
    ball_sync(ball_);
  }
  ball_.state.accel = {};
  ball_.known = true;
  ball_.pos_age = 0;
  if (seen->dist_chg && seen->dir_chg) ball_.vel_age = 0;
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
    obs.pos_sigma = 0.03 * *o.dist + 0.1 + self_.pos_sigma;
    obs.last_seen = see.time;
    // Association: the same identity first, else the nearest compatible track inside the gate.
    std::optional<std::size_t> best;
    if (obs.side != Side::Neutral && obs.unum) {
      for (std::size_t i = 0; i < players_.size(); ++i)
        if (!matched[i] && players_[i].side == obs.side && players_[i].unum == obs.unum) best = i;
    }
    if (!best) {
      double best_d = 1e9;
      for (std::size_t i = 0; i < players_.size(); ++i) {
        const auto& p = players_[i];
        if (matched[i]) continue;
        if (obs.side != Side::Neutral && p.side != Side::Neutral && p.side != obs.side) continue;
        if (obs.unum && p.unum && *p.unum != *obs.unum) continue;
        const double dd = p.pos.dist(obs.pos);
        const double gate = config_.player_gate + 1.1 * p.age + 0.05 * *o.dist;
        if (dd < gate && dd < best_d) best_d = dd, best = i;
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
      if (!o.dist_chg && old_age >= 1 && old_age <= 3) p.vel = (obs.pos - old_pos) * (0.4 / old_age);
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
  const double half = view_half_angle(self_.view_width) - 5.0;
  std::vector<PlayerEstimate> kept;
  kept.reserve(players_.size());
  for (std::size_t i = 0; i < players_.size(); ++i) {
    const auto& p = players_[i];
    if (!matched[i]) {
      const Vec2 rel = p.pos - self_.state.pos;
      const double ang = std::fabs((rel.dir() - self_.head()).deg());
      const bool in_view = rel.length() < config_.unseen_drop_dist && ang < half && p.pos_sigma < rel.length();
      if (in_view || rel.length() < server_.visible_distance - 0.5) {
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
            q.pos.dist(p.pos) < 2.0 + 1.1 * p.age)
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

void WorldModel::on_hear(const protocol::Hear& hear) {
  ++stats_.hears;
  using From = protocol::Hear::From;
  if (hear.from == From::Referee && hear.message) {
    const std::string& m = *hear.message;
    if (auto pm = play_mode_from_string(m)) {
      mode_ = *pm;
    } else if (m.rfind("goal_l_", 0) == 0 || m.rfind("goal_r_", 0) == 0) {
      const bool left = m[5] == 'l';
      int n = 0;
      for (char c : m.substr(7))
        if (c >= '0' && c <= '9') n = n * 10 + (c - '0');
      (left ? score_l_ : score_r_) = n;
      mode_ = left ? PlayMode::AfterGoalLeft : PlayMode::AfterGoalRight;
    } else if (m == "half_time" || m == "time_extended") {
      mode_ = PlayMode::BeforeKickOff;
    } else if (m == "time_up" || m == "time_up_without_a_team") {
      mode_ = PlayMode::TimeOver;
    }
    return;
  }
  if (hear.from == From::Teammate && hear.unum && hear.message && *hear.unum >= 1 && *hear.unum <= kMaxPlayers) {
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
        const double sig = 0.03 * d + 0.1;
        const double vsig = 0.006 * d + 0.06;
        const bool better = !ball_.known || ball_.pos_sigma > sig;
        if (!ball_.known || !ball_update_pos(ball_, b.pos, sig * sig, 3.0)) {
          if (better) {
            ball_reset(ball_, b.pos, sig * sig, b.vel, vsig * vsig);
            ball_.known = true;
            ball_.pos_age = std::min(ball_.pos_age, 1);
            ball_.from_heard = true;
          }
        } else {
          if (!ball_update_vel(ball_, b.vel, vsig * vsig, 3.0) && better) {
            // The speaker saw it kicked (its velocity is far from ours): take its velocity.
            ball_.state.vel = b.vel;
            ball_.cov_pv = 0.0;
            ball_.cov_vv = vsig * vsig;
            ball_sync(ball_);
          }
          if (better) ball_.pos_age = std::min(ball_.pos_age, 1);
        }
      }
      // The speaker's own position updates its track when ours is older.
      PlayerEstimate* track = nullptr;
      for (auto& p : players_)
        if (p.side == side_ && p.unum == h.unum) track = &p;
      if (!track) {
        players_.push_back(PlayerEstimate{});
        track = &players_.back();
        track->side = side_;
        track->unum = h.unum;
        track->age = 1000;
        ++stats_.players_created;
      }
      if (track->age >= 1) {
        track->pos = h.say->sender_pos;
        track->vel = {};
        track->age = 1;
        track->pos_sigma = 0.3;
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
