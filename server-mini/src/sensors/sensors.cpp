#include "unison/server/sensors.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "unison/model/pitch.hpp"
#include "unison/model/view.hpp"

namespace unison::server {
namespace {

constexpr double kEps = 1.0e-10;  // rcssserver's EPS in the log quantization

double rint_deg(double deg) { return std::rint(deg); }

/// rcssserver's Rad2IDeg: degrees (a * (180/pi), the same constant product) truncated toward
/// zero, NOT rounded. The sense_body head angle and speed direction, the hear direction and the
/// arm direction use it (bodysender.cpp, audio.cpp); the see uses Rad2IDegRound (v7+).
double trunc_deg_of_rad(double rad) { return std::trunc(rad * (180.0 / std::numbers::pi)); }

Angle head_dir(const PlayerState& p) { return p.body + p.neck; }

/// Focus point [global]: the v18 point the player concentrates on (at the head when dist 0).
Vec2 focus_point(const PlayerState& p, const SensorState& s) {
  return p.pos + Vec2::polar(s.focus_dist, head_dir(p) + Angle::deg(s.focus_dir));
}

/// Observed distance of a flag/goal (landmark) or of the ball/a player (rcssserver 19
/// visualsenderplayer.cpp): the quantisation model (QuantizeObservation: the log-quantised
/// distance and focus distance averaged, then 0.1 steps; v18+ with the focus point, older
/// protocols with the focus at the head, i.e. f == d) or, after (gaussian_see), the Gaussian model
/// (GaussianObservation: N(d, d*rate + f*focus_rate), clipped at 0 and NOT quantised: rcssserver
/// prints it with 6 significant digits).
double observe_dist(double d, double f, double qstep, bool landmark, const SensorState& s,
                    const PlayerType& t, Rng& rng) {
  if (s.gaussian) {
    const double sigma = landmark ? d * t.land_dist_noise_rate + f * t.land_focus_dist_noise_rate
                                  : d * t.dist_noise_rate + f * t.focus_dist_noise_rate;
    return std::max(0.0, rng.normal(d, sigma));
  }
  if (s.version < 18) f = d;  // the cached focus point is the observer's position before v18
  const double dq = std::exp(quantize(std::log(d + kEps), qstep));
  const double fq = std::exp(quantize(std::log(f + kEps), qstep));
  return quantize(std::max(0.0, d - ((f - fq) + (d - dq)) / 2.0), 0.1);
}

/// rcssserver's decide(prob) of the "no fuller information" probability
/// (noisy - far) / (too_far - far), taken with the NOISY distance: certain below far, never
/// beyond too_far, a coin flip between. Returns true when the fuller information is given.
bool fuller(double noisy, double far, double too_far, Rng& rng) {
  if (too_far <= far) return noisy <= far;  // team_far == team_too_far by default: a step
  const double no = (noisy - far) / (too_far - far);
  if (no >= 1.0) return false;
  if (no <= 0.0) return true;
  return !(rng.uniform(0.0, 1.0) < no);
}

/// (dist_chg, dir_chg) of an object with position/velocity (pos, vel) seen by p (calcVel of
/// both observation models): dir_chg in 0.1 deg steps (0 stays 0); dist_chg quantised as
/// noisy_dist * Quantize(chg / dist, 0.02) by the quantisation model, and as
/// Quantize(chg * noisy_dist / dist, 0.01) by the Gaussian one.
std::pair<double, double> changes(const PlayerState& p, Vec2 pos, Vec2 vel, double dist, double noisy,
                                  bool gaussian) {
  if (dist == 0.0) return {0.0, 0.0};
  const Vec2 rvel = vel - p.vel;
  const Vec2 e = (pos - p.pos) * (1.0 / dist);
  const double dist_chg = rvel.dot(e);
  const double dir_chg = rad_to_deg((rvel.y * e.x - rvel.x * e.y) / dist);
  const double qdir = dir_chg == 0.0 ? 0.0 : quantize(dir_chg, 0.1);
  if (gaussian) return {quantize(dist_chg * (noisy / dist), 0.01), qdir};
  return {noisy * quantize(dist_chg / dist, 0.02), qdir};
}

/// The arm of a pointing player as others see it (VisualSenderPlayerV8::calcPointDir): the
/// direction of its target relative to the observer's head, with Gaussian noise whose sigma grows
/// from 1.25 deg with (dist / team_too_far_length)^4 up to 180 deg; whole degrees.
double seen_point_dir(const PlayerState& me, const PlayerState& q, Vec2 target, const PlayerType& t,
                      Rng& rng) {
  const double rel = ((target - q.pos).dir() - head_dir(me)).rad();
  const double min_noise = deg_to_rad(2.5) * 0.5;
  const double sigma =
      std::pow(me.pos.dist(q.pos) / t.team_too_far_length, 4) * (std::numbers::pi - min_noise) + min_noise;
  return rint_deg(Angle::rad(rng.normal(rel, sigma)).deg());
}

const Vec2* point_target_of(std::span<const PointingArm> arms, PlayerId id) {
  for (const PointingArm& a : arms)
    if (a.who == id) return &a.target;
  return nullptr;
}

/// The card a player carries (rcssserver: red when the card count is 2, yellow when 1).
protocol::Card card_of(const Match& m, PlayerId id) {
  const int cards = m.discipline(id).cards;
  return cards >= 2 ? protocol::Card::Red : cards == 1 ? protocol::Card::Yellow : protocol::Card::None;
}

}  // namespace

double quantize(double v, double q) { return std::rint(v / q) * q; }

double quantize_dist(double d, double qstep) {
  return quantize(std::exp(quantize(std::log(d + kEps), qstep)), 0.1);
}

double view_width_deg(const SensorState& s) {
  // server::visible_angle at its default: the sensor state does not carry the match's parameters.
  static const double kVisibleAngle = ServerParams{}.visible_angle;
  return view_cone_deg(s.width, synch_see_mode(s.version, s.synch_see), kVisibleAngle);
}

int see_interval_steps(ViewWidth w) {
  switch (w) {
    case ViewWidth::Narrow: return 1;
    case ViewWidth::Normal: return 2;
    case ViewWidth::Wide: return 3;
  }
  return 2;
}

double hear_direction(const PlayerState& listener, Vec2 from_pos) {
  // AudioSenderPlayer: Rad2IDeg(angleFromBody(speaker)): relative to the listener's BODY (the
  // neck is not taken off) and truncated toward zero (fixtures golden/sensors: all 49 hears).
  return trunc_deg_of_rad(((from_pos - listener.pos).dir() - listener.body).rad());
}

protocol::SenseBody make_sense_body(const Match& m, const PlayerState& p, const SensorState& s) {
  protocol::SenseBody b;
  b.time = m.time();
  b.view_quality = s.quality;
  b.view_width = s.width;
  b.stamina = p.stamina;
  b.effort = p.effort;
  b.stamina_capacity = p.capacity;
  b.speed = quantize(p.vel.length(), 0.01);
  // BodySenderPlayerV5/V6: Rad2IDeg, truncated toward zero (golden/sensors: all 838 speed
  // directions of the three runs whose truncation and rounding differ are truncated). A rounded head angle
  // gives the player a neck up to 0.5 deg off, and so its body estimate from the see.
  b.speed_dir = trunc_deg_of_rad((p.vel.dir() - head_dir(p)).rad());
  b.head_angle = trunc_deg_of_rad(p.neck.rad());
  b.kick = p.counts.kick;
  b.dash = p.counts.dash;
  b.turn = p.counts.turn;
  b.say = s.say;
  b.turn_neck = p.counts.turn_neck;
  b.catch_count = p.counts.catch_;
  b.move = p.counts.move;
  b.change_view = s.change_view;
  if (s.version >= 18) b.change_focus = s.change_focus;
  b.arm.movable = s.arm_movable;
  b.arm.expires = s.arm_expires;
  if (s.point_target && s.arm_expires > 0) {
    const Vec2 rel = *s.point_target - p.pos;
    b.arm.target_dist = quantize(rel.length(), 0.1);  // rcssserver: quantized like a landmark
    // Arm::State: the target relative to the HEAD, rounded to 0.1 deg, then printed as (int).
    b.arm.target_dir = std::trunc(std::rint((rel.dir() - head_dir(p)).deg() * 10.0) * 0.1);
  }
  b.arm.count = s.pointto;
  b.focus_target = s.attention;
  b.focus_count = s.attentionto;
  b.tackle_expires = p.tackle_cycles;
  b.tackle_count = p.counts.tackle;
  b.collision_ball = p.collided_ball;
  b.collision_player = p.collided_player;
  b.collision_post = p.collided_post;
  b.foul_charged = p.foul_cycles;
  b.card = card_of(m, p.id);
  if (s.version >= 18) {
    b.focus_point_dist = s.focus_dist;
    b.focus_point_dir = s.focus_dir;
  }
  return b;
}

protocol::See make_see(const Match& m, const PlayerState& p, const SensorState& s, Rng& rng,
                       std::span<const PointingArm> arms) {
  protocol::See see;
  see.time = m.time();
  const ServerParams& sp = m.params();
  const PlayerType& t = m.player_types()[static_cast<std::size_t>(p.type_id)];
  const double half_width = view_width_deg(s) / 2.0;
  const Angle head = head_dir(p);
  const Vec2 fp = focus_point(p, s);
  // visualsenderplayer.cpp: inside the cone when |dir| < visible_angle / 2 (strictly), and
  // within the type's max observation length; otherwise the capital name (F)/(B)/(P) up to
  // visible_distance (inclusive).
  auto in_cone = [&](double rel_deg) { return std::fabs(rel_deg) < half_width; };

  // Flags and goals (the 55 landmarks of pitch.hpp, in rcssserver's order).
  for (const Landmark& lm : flags()) {
    const Vec2 rel = lm.pos - p.pos;
    const double d = rel.length();
    const double dir_exact = (rel.dir() - head).deg();
    const bool seen = in_cone(dir_exact) && d < t.flag_max_observation_length;
    if (!seen && d > sp.visible_distance) continue;
    protocol::SeenObject o;
    o.name.kind = lm.kind == LandmarkKind::Goal ? protocol::ObjectKind::Goal : protocol::ObjectKind::Flag;
    const double qd = observe_dist(d, lm.pos.dist(fp), sp.quantize_step_l, true, s, t, rng);
    o.dist = qd;
    o.dir = rint_deg(dir_exact);
    if (!seen) {
      o.name.out_of_view = true;  // (F) / (G)
    } else {
      o.name.id = std::string(lm.name.substr(2));  // "f c t" -> "c t"; "g r" -> "r"
      if (fuller(qd, t.flag_chg_far_length, t.flag_chg_too_far_length, rng)) {
        const auto [dc, ac] = changes(p, lm.pos, Vec2{}, d, qd, s.gaussian);
        o.dist_chg = dc;
        o.dir_chg = ac;
      }
    }
    see.objects.push_back(std::move(o));
  }

  // Ball.
  {
    const BallState& b = m.ball();
    const Vec2 rel = b.pos - p.pos;
    const double d = rel.length();
    const double dir_exact = (rel.dir() - head).deg();
    const bool seen = in_cone(dir_exact) && d < t.ball_max_observation_length;
    if (seen || d <= sp.visible_distance) {
      protocol::SeenObject o;
      o.name.kind = protocol::ObjectKind::Ball;
      const double qd = observe_dist(d, b.pos.dist(fp), sp.quantize_step, false, s, t, rng);
      o.dist = qd;
      o.dir = rint_deg(dir_exact);
      if (!seen) {
        o.name.out_of_view = true;  // (B)
      } else if (fuller(qd, t.ball_vel_far_length, t.ball_vel_too_far_length, rng)) {
        const auto [dc, ac] = changes(p, b.pos, b.vel, d, qd, s.gaussian);
        o.dist_chg = dc;
        o.dir_chg = ac;
      }
      see.objects.push_back(std::move(o));
    }
  }

  // Players: team name, then uniform number by the noisy distance; with the number come the
  // velocity changes and the body/head directions; the arm direction and the t/k markers come
  // with every in-cone form that shows the team (sendHighPlayer / SerializerPlayerStdv13).
  for (const PlayerState& q : m.players()) {
    if (!q.enabled || q.id == p.id) continue;
    const Vec2 rel = q.pos - p.pos;
    const double d = rel.length();
    const double dir_exact = (rel.dir() - head).deg();
    const bool seen = in_cone(dir_exact) && d < t.player_max_observation_length;
    if (!seen && d > sp.visible_distance) continue;
    protocol::SeenObject o;
    o.name.kind = protocol::ObjectKind::Player;
    const double qd = observe_dist(d, q.pos.dist(fp), sp.quantize_step, false, s, t, rng);
    o.dist = qd;
    o.dir = rint_deg(dir_exact);
    if (!seen) {
      o.name.out_of_view = true;  // (P)
    } else if (fuller(qd, t.team_far_length, t.team_too_far_length, rng)) {
      o.name.team = m.team(q.id.side).name;
      if (fuller(qd, t.unum_far_length, t.unum_too_far_length, rng)) {
        o.name.unum = q.id.unum;
        o.name.goalie = q.goalie;
        const auto [dc, ac] = changes(p, q.pos, q.vel, d, qd, s.gaussian);
        o.dist_chg = dc;
        o.dir_chg = ac;
        o.body = rint_deg((q.body - head).deg());
        o.head = rint_deg((q.body + q.neck - head).deg());
      }
      if (const Vec2* target = point_target_of(arms, q.id))
        o.point_dir = seen_point_dir(p, q, *target, t, rng);
      o.tackle = q.tackle_cycles > 0;
      o.kick = !o.tackle && q.last.kicked;
    }
    see.objects.push_back(std::move(o));
  }

  // Lines (sendLines/sendLine): the line whose outward normal (flipped when the observer is
  // beyond it) is within 90 deg of the view axis and that the axis crosses within the pitch; at
  // most one inside the pitch, two outside, in the order l r t b. Distance along the view axis,
  // log-quantised with quantize_step_l in both observation models (no focus, no Gaussian noise);
  // dir = the normal's direction relative to the head, folded by 90 deg.
  const bool inside = std::fabs(p.pos.x) < Pitch::kHalfLength && std::fabs(p.pos.y) < Pitch::kHalfWidth;
  const int max_lines = inside ? 1 : 2;
  int line_count = 0;
  for (const Landmark& lm : lines()) {
    if (line_count >= max_lines) break;
    const bool vert = lm.pos.y == 0.0;  // "l l" (-52.5, 0), "l r"; "l t" (0, -34), "l b"
    const double c = vert ? lm.pos.x : lm.pos.y;
    const double self = vert ? p.pos.x : p.pos.y;
    Angle normal = lm.pos.dir();
    if ((c < 0.0 && self < c) || (c > 0.0 && self > c)) normal = normal + Angle::deg(180.0);
    const double sight = (normal - head).rad();  // (-pi, pi]
    if (std::fabs(sight) >= std::numbers::pi / 2.0) continue;
    const double p2l = c - self;
    // where the view axis meets the line, along the line (y for l l/l r, x for l t/l b)
    const double along = vert ? p.pos.y + p2l * std::tan(head.rad()) : p.pos.x + p2l / std::tan(head.rad());
    const Segment seg = line_segment(lm);
    const double lo = vert ? std::min(seg.a.y, seg.b.y) : std::min(seg.a.x, seg.b.x);
    const double hi = vert ? std::max(seg.a.y, seg.b.y) : std::max(seg.a.x, seg.b.x);
    if (!(along >= lo && along <= hi)) continue;
    protocol::SeenObject o;
    o.name.kind = protocol::ObjectKind::Line;
    o.name.id = std::string(lm.name.substr(2));
    o.dist = quantize_dist(std::fabs(p2l / std::cos(sight)), sp.quantize_step_l);
    o.dir =
        rint_deg(rad_to_deg(sight > 0.0 ? sight - std::numbers::pi / 2.0 : sight + std::numbers::pi / 2.0));
    see.objects.push_back(std::move(o));
    ++line_count;
  }
  return see;
}

protocol::Fullstate make_fullstate(const Match& m, const PlayerState& p, const SensorState& s,
                                   std::span<const PointingArm> arms) {
  protocol::Fullstate f;
  f.time = m.time();
  f.play_mode = std::string(m.fullstate_mode_name());  // goalie_catch_ball_l/r while held
  f.view_quality = s.quality;
  f.view_width = s.width;
  f.counts = {p.counts.kick, p.counts.dash,      p.counts.turn, p.counts.catch_,
              p.counts.move, p.counts.turn_neck, s.change_view, s.say};
  if (s.version >= 18) f.counts.push_back(s.change_focus);
  f.arm.movable = s.arm_movable;
  f.arm.expires = s.arm_expires;
  f.arm.count = s.pointto;
  const Side my = p.id.side;
  f.score_left = m.team(my).score;
  f.score_right = m.team(opposite(my)).score;
  f.ball_x = m.ball().pos.x;
  f.ball_y = m.ball().pos.y;
  f.ball_vx = m.ball().vel.x;
  f.ball_vy = m.ball().vel.y;
  for (const PlayerState& q : m.players()) {
    if (!q.enabled) continue;
    protocol::FullstatePlayer fp;
    fp.side = q.id.side;
    fp.unum = q.id.unum;
    fp.goalie = q.goalie;
    fp.type = q.type_id;
    fp.x = q.pos.x;
    fp.y = q.pos.y;
    fp.vx = q.vel.x;
    fp.vy = q.vel.y;
    fp.body = q.body.deg();
    fp.neck = q.neck.deg();
    fp.tackle = q.tackle_cycles > 0;
    fp.kick = !fp.tackle && q.last.kicked;
    if (s.version >= 14) {
      // SerializerPlayerStdv14::serializeFSPlayerState: t, else k, else f (foul charged); y/r.
      fp.foul = !fp.tackle && !fp.kick && q.foul_cycles > 0;
      fp.card = card_of(m, q.id);
    }
    if (const Vec2* target = point_target_of(arms, q.id)) {
      // fullstatesender.cpp: the target relative to the pointer's head, unquantised, in radians.
      const Vec2 rel = *target - q.pos;
      fp.point_dist = rel.length();
      fp.point_dir = (rel.dir() - head_dir(q)).rad();
    }
    if (s.version >= 18) {
      fp.focus_dist = 0.0;
      fp.focus_dir = 0.0;
    }
    fp.stamina = q.stamina;
    fp.effort = q.effort;
    fp.recovery = q.recovery;
    fp.capacity = q.capacity;
    f.players.push_back(fp);
  }
  return f;
}

}  // namespace unison::server
