#include "unison/server/sensors.hpp"

#include <algorithm>
#include <cmath>

#include "unison/model/pitch.hpp"

namespace unison::server {
namespace {

constexpr double kEps = 1.0e-10;  // rcssserver's EPS in the log quantization

double rint_deg(double deg) { return std::rint(deg); }

Angle head_dir(const PlayerState& p) { return p.body + p.neck; }

/// Relative direction [deg, rounded] of a global direction, relative to the head.
double rel_dir(const PlayerState& p, Angle global) { return rint_deg((global - head_dir(p)).deg()); }

/// Focus point [global]: the v18 point the player concentrates on (at the head when dist 0).
Vec2 focus_point(const PlayerState& p, const SensorState& s) {
  return p.pos + Vec2::polar(s.focus_dist, head_dir(p) + Angle::deg(s.focus_dir));
}

/// Observed distance: v18 focus-point quantization (newer visualsenderplayer.cpp
/// QuantizeObservation) or, after (gaussian_see), rcssserver 19's GaussianObservation.
double observe_dist(double d, double f, double qstep, bool landmark, const SensorState& s, const PlayerType& t,
                    Rng& rng) {
  if (s.gaussian) {
    const double sigma = landmark ? d * t.land_dist_noise_rate + f * t.land_focus_dist_noise_rate
                                  : d * t.dist_noise_rate + f * t.focus_dist_noise_rate;
    return quantize(std::max(0.0, rng.normal(d, sigma)), 0.1);
  }
  if (s.version < 18) return quantize_dist(d, qstep);
  const double dq = quantize_dist(d, qstep);
  const double fq = quantize_dist(f, qstep);
  return quantize(std::max(0.0, d - ((f - fq) + (d - dq)) / 2.0), 0.1);
}

/// Probability of the fuller information between a "far" and a "too far" distance: 1 below far,
/// 0 beyond too_far, linear between (rcssserver's identity-by-distance).
bool fuller(double d, double far, double too_far, Rng& rng) {
  if (d <= far) return true;
  if (d >= too_far) return false;
  return rng.uniform(0.0, 1.0) < (too_far - d) / (too_far - far);
}

/// (dist_chg, dir_chg) of an object with position/velocity (pos, vel) seen by p (visualsender
/// calcChange), quantized as rcssserver: dist_chg = qdist * Quantize(chg/dist, 0.02), dir_chg
/// to 0.1 deg.
std::pair<double, double> changes(const PlayerState& p, Vec2 pos, Vec2 vel, double dist, double qdist) {
  const Vec2 rel = pos - p.pos;
  const Vec2 rvel = vel - p.vel;
  const double len = rel.length();
  if (len < kEps) return {0.0, 0.0};
  const Vec2 e = rel * (1.0 / len);
  const double dist_chg = rvel.dot(e);
  const double dir_chg = rad_to_deg((rvel.y * e.x - rvel.x * e.y) / len);
  (void)dist;
  return {qdist * quantize(dist_chg / len, 0.02), quantize(dir_chg, 0.1)};
}

protocol::Card card_of(const PlayerState&) { return protocol::Card::None; }

}  // namespace

double quantize(double v, double q) { return std::rint(v / q) * q; }

double quantize_dist(double d, double qstep) { return quantize(std::exp(quantize(std::log(d + kEps), qstep)), 0.1); }

double view_width_deg(const SensorState& s) {
  if (s.synch_see || s.version >= 18) {
    switch (s.width) {
      case ViewWidth::Narrow: return 60.0;
      case ViewWidth::Normal: return 120.0;
      case ViewWidth::Wide: return 180.0;
    }
  }
  switch (s.width) {
    case ViewWidth::Narrow: return 45.0;
    case ViewWidth::Normal: return 90.0;
    case ViewWidth::Wide: return 180.0;
  }
  return 90.0;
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
  return rel_dir(listener, (from_pos - listener.pos).dir());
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
  b.speed_dir = rel_dir(p, p.vel.dir());
  b.head_angle = rint_deg(p.neck.deg());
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
    b.arm.target_dir = rint_deg((rel.dir() - p.body).deg());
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
  b.card = card_of(p);
  if (s.version >= 18) {
    b.focus_point_dist = s.focus_dist;
    b.focus_point_dir = s.focus_dir;
  }
  return b;
}

protocol::See make_see(const Match& m, const PlayerState& p, const SensorState& s, Rng& rng) {
  protocol::See see;
  see.time = m.time();
  const ServerParams& sp = m.params();
  const PlayerType& t = m.player_types()[static_cast<std::size_t>(p.type_id)];
  const double half_width = view_width_deg(s) / 2.0;
  const Angle head = head_dir(p);
  const Vec2 fp = focus_point(p, s);

  auto in_cone = [&](double rel_deg) { return std::fabs(rel_deg) <= half_width; };

  // Flags and goals (the 55 landmarks of pitch.hpp).
  for (const Landmark& lm : flags()) {
    const Vec2 rel = lm.pos - p.pos;
    const double d = rel.length();
    const double dir_exact = (rel.dir() - head).deg();
    protocol::SeenObject o;
    o.name.kind = lm.kind == LandmarkKind::Goal ? protocol::ObjectKind::Goal : protocol::ObjectKind::Flag;
    if (!in_cone(dir_exact)) {
      if (d > sp.visible_distance) continue;
      o.name.out_of_view = true;  // (F) / (G)
    } else {
      o.name.id = std::string(lm.name.substr(2));  // "f c t" -> "c t"; "g r" -> "r"
    }
    const double qd = observe_dist(d, lm.pos.dist(fp), sp.quantize_step_l, true, s, t, rng);
    o.dist = qd;
    o.dir = rint_deg(dir_exact);
    if (!o.name.out_of_view && fuller(d, t.flag_chg_far_length, t.flag_chg_too_far_length, rng)) {
      const auto [dc, ac] = changes(p, lm.pos, Vec2{}, d, qd);
      o.dist_chg = dc;
      o.dir_chg = ac;
    }
    see.objects.push_back(std::move(o));
  }

  // Ball.
  {
    const BallState& b = m.ball();
    const Vec2 rel = b.pos - p.pos;
    const double d = rel.length();
    const double dir_exact = (rel.dir() - head).deg();
    protocol::SeenObject o;
    o.name.kind = protocol::ObjectKind::Ball;
    bool seen = true;
    if (!in_cone(dir_exact)) {
      if (d > sp.visible_distance) seen = false;
      o.name.out_of_view = true;
    }
    if (seen && d <= t.ball_max_observation_length) {
      const double qd = observe_dist(d, b.pos.dist(fp), sp.quantize_step, false, s, t, rng);
      o.dist = qd;
      o.dir = rint_deg(dir_exact);
      if (!o.name.out_of_view && fuller(d, t.ball_vel_far_length, t.ball_vel_too_far_length, rng)) {
        const auto [dc, ac] = changes(p, b.pos, b.vel, d, qd);
        o.dist_chg = dc;
        o.dir_chg = ac;
      }
      see.objects.push_back(std::move(o));
    }
  }

  // Players.
  for (const PlayerState& q : m.players()) {
    if (!q.enabled || q.id == p.id) continue;
    const Vec2 rel = q.pos - p.pos;
    const double d = rel.length();
    const double dir_exact = (rel.dir() - head).deg();
    protocol::SeenObject o;
    o.name.kind = protocol::ObjectKind::Player;
    if (!in_cone(dir_exact)) {
      if (d > sp.visible_distance) continue;
      o.name.out_of_view = true;  // (P)
    } else {
      if (d > t.player_max_observation_length) continue;
      if (fuller(d, t.team_far_length, t.team_too_far_length, rng)) {
        o.name.team = m.team(q.id.side).name;
        if (fuller(d, t.unum_far_length, t.unum_too_far_length, rng)) {
          o.name.unum = q.id.unum;
          o.name.goalie = q.goalie;
        }
      }
    }
    const double qd = observe_dist(d, q.pos.dist(fp), sp.quantize_step, false, s, t, rng);
    o.dist = qd;
    o.dir = rint_deg(dir_exact);
    if (!o.name.out_of_view && o.name.unum && d <= t.unum_far_length) {
      const auto [dc, ac] = changes(p, q.pos, q.vel, d, qd);
      o.dist_chg = dc;
      o.dir_chg = ac;
      o.body = rint_deg((q.body - head).deg());
      o.head = rint_deg((q.body + q.neck - head).deg());
      o.tackle = q.tackle_cycles > 0;
      o.kick = !o.tackle && q.last.kicked;
    } else if (!o.name.out_of_view && fuller(d, t.unum_far_length, t.unum_too_far_length, rng)) {
      const auto [dc, ac] = changes(p, q.pos, q.vel, d, qd);
      o.dist_chg = dc;
      o.dir_chg = ac;
    }
    see.objects.push_back(std::move(o));
  }

  // Lines: where the view centre line crosses a touch/goal line (visualsenderplayer sendLine):
  // dist to the crossing, dir = normal direction of the line relative to the head, folded by 90.
  for (const Landmark& lm : lines()) {
    const Segment seg = line_segment(lm);
    const Vec2 a = seg.a, bb = seg.b;
    const Vec2 ray{head.cos(), head.sin()};
    const Vec2 e = bb - a;
    const double denom = ray.cross(e);
    if (std::fabs(denom) < 1e-12) continue;
    const Vec2 ap = a - p.pos;
    const double tr = ap.cross(e) / denom;   // along the ray
    const double ts = ap.cross(ray) / denom; // along the segment
    if (tr <= 0.0 || ts < 0.0 || ts > 1.0) continue;
    const double d = tr;
    // The outward normal of each line: l l 180, l r 0, l t -90, l b 90 (y down).
    const Angle normal = lm.pos.dir();
    double dir = rint_deg((normal - head).deg());
    dir = dir > 0.0 ? dir - 90.0 : dir + 90.0;
    protocol::SeenObject o;
    o.name.kind = protocol::ObjectKind::Line;
    o.name.id = std::string(lm.name.substr(2));
    const Vec2 cross = p.pos + ray * d;
    o.dist = observe_dist(d, cross.dist(fp), sp.quantize_step_l, true, s, t, rng);
    o.dir = dir;
    see.objects.push_back(std::move(o));
  }
  return see;
}

protocol::Fullstate make_fullstate(const Match& m, const PlayerState& p, const SensorState& s) {
  protocol::Fullstate f;
  f.time = m.time();
  f.play_mode = std::string(m.fullstate_mode_name());  // goalie_catch_ball_l/r while held
  f.view_quality = s.quality;
  f.view_width = s.width;
  f.counts = {p.counts.kick, p.counts.dash, p.counts.turn, p.counts.catch_, p.counts.move,
              p.counts.turn_neck, s.change_view, s.say};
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
