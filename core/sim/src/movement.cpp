// Object movement: rcssserver MPObject::_inc, incl. its goal-post handling (object.cpp).

#include <algorithm>
#include <cmath>

#include "unison/sim/physics.hpp"

namespace unison::sim {

double normalize_angle_rad(double a) {
  constexpr double two_pi = 2.0 * kPi;
  if (std::fabs(a) > two_pi) a = std::fmod(a, two_pi);
  if (a < -kPi) a += two_pi;
  if (a > kPi) a -= two_pi;
  return a;
}

Vec2 polar_noise(double max_r, Rng& rng) {
  if (max_r == 0.0) return {};
  // |U(-m, m)| is distributed as U(0, m) (rcssserver: drand(0, m)), and is 0 with ZeroNoiseRng.
  const double r = std::fabs(rng.uniform(-max_r, max_r));
  const double th = rng.uniform(-kPi, kPi);
  return polar(r, th);
}

MoveLimits ball_limits(const ServerParams& sp) {
  return {sp.ball_size, sp.ball_decay, sp.ball_rand, sp.ball_speed_max, sp.ball_accel_max};
}

MoveLimits player_limits(const PlayerType& type, const ServerParams& sp, Side side, bool y_negative) {
  double rand = sp.player_rand;
  if (sp.team_actuator_noise) rand *= (side == Side::Right ? sp.prand_factor_r : sp.prand_factor_l);
  // Player::maxAccel/maxSpeed: on the top half (y < 0) both are scaled by the side's slowness.
  const double slow = y_negative ? (side == Side::Right ? sp.slowness_on_top_for_right_team
                                                        : sp.slowness_on_top_for_left_team)
                                 : 1.0;
  return {type.player_size, type.player_decay, rand, type.player_speed_max * slow,
          sp.player_accel_max * slow};
}

namespace {

struct PostCircle {
  Vec2 center;
  double radius;
  friend bool operator==(const PostCircle&, const PostCircle&) = default;
};

// The goal post nearest to pos (by quadrant, as rcssserver's nearestPost: y > 0 strictly picks
// the posts at +y, x > 0 strictly the right goal), grown by the object's radius.
PostCircle nearest_post(const Vec2& pos, double size, const ServerParams& sp) {
  const double r = ServerParams::kGoalPostRadius;
  const double px = ServerParams::kPitchLength * 0.5 - r;
  const double py = sp.goal_width * 0.5 + r;
  const Vec2 c{pos.x > 0 ? px : -px, pos.y > 0 ? py : -py};
  return {c, r + size};
}

// PVector::between: p inside the axis-aligned box spanned by a and b (inclusive).
bool between(const Vec2& p, Vec2 a, Vec2 b) {
  if (a.x > b.x) std::swap(a, b);
  if (a.x <= p.x && p.x <= b.x) {
    return a.y < b.y ? (a.y <= p.y && p.y <= b.y) : (a.y >= p.y && p.y >= b.y);
  }
  return false;
}

// Where the segment begin->end first enters the circle, with rcssserver's selection of the two
// line/circle intersections (object.cpp intersect()): an intersection equal to `begin` whose
// partner is outside the segment is a tangent "fake collision" of an object moving away.
std::optional<Vec2> segment_circle_entry(const Vec2& begin, const Vec2& end, const PostCircle& circle) {
  if (begin == end) return std::nullopt;
  // Work relative to the centre (rcssserver recurses with the translated points).
  const Vec2 b = begin - circle.center;
  const Vec2 e = end - circle.center;
  if (length(b - e) < length(b) - circle.radius) return std::nullopt;  // cannot reach the circle
  const double dx = e.x - b.x;
  const double dy = e.y - b.y;
  const double dr = std::sqrt(dx * dx + dy * dy);
  const double d = b.x * e.y - e.x * b.y;
  double disc = circle.radius * circle.radius * dr * dr - d * d;
  if (disc <= 0.0) return std::nullopt;  // misses or touches
  disc = std::sqrt(disc);
  const double dr2 = dr * dr;
  const double x1 = (d * dy + dx * disc) / dr2;
  const double x2 = (d * dy - dx * disc) / dr2;
  const double y1 = (-d * dx + std::fabs(dy) * disc) / dr2;
  const double y2 = (-d * dx - std::fabs(dy) * disc) / dr2;
  Vec2 first = dy < 0 ? Vec2{x2, y1} : Vec2{x1, y1};
  Vec2 second = dy < 0 ? Vec2{x1, y2} : Vec2{x2, y2};
  const bool first_in = between(first, b, e);
  const bool second_in = between(second, b, e);
  if (!first_in && !second_in) return std::nullopt;
  Vec2 inter;
  if (!first_in) {
    inter = second;
    second = first;
  } else if (!second_in) {
    inter = first;
  } else if (length(b - first) < length(b - second)) {
    inter = first;
  } else {
    inter = second;
    second = first;
  }
  if (inter == b && !between(second, b, e)) return std::nullopt;
  return inter + circle.center;
}

}  // namespace

bool move_object_step(Vec2& pos, Vec2& vel, Vec2& accel, const MoveLimits& lim, const ServerParams& sp,
                      Rng& rng) {
  // Speed is capped only in a step with an acceleration: a trainer-set ball velocity of 5 m/cycle
  // rolls on unclamped (rcssserver behaviour, ball_roll_v5_unclamped).
  if (accel.x != 0.0 || accel.y != 0.0) {
    const double a = length(accel);
    if (a > lim.max_accel) accel *= lim.max_accel / a;
    vel += accel;
    const double v = length(vel);
    if (v > lim.max_speed) vel *= lim.max_speed / v;
  }
  vel += polar_noise(lim.rand * length(vel), rng);

  bool hit_post = false;
  PostCircle post = nearest_post(pos, lim.size, sp);
  // Already overlapping a post (placed there or pushed): put it on the post's rim and mirror the
  // velocity about the tangent.
  while (length(pos - post.center) < post.radius) {
    Vec2 diff = pos - post.center;
    if (diff == Vec2{}) {
      diff = polar(post.radius, rng.uniform(-kPi, kPi));
    } else {
      diff *= post.radius / std::max(length(diff), kEps);
    }
    pos = post.center + diff;
    while (length(pos - post.center) < post.radius) {
      const double l = length(diff) * 1.01;
      diff *= l / std::max(length(diff), kEps);
      pos = post.center + diff;
    }
    if (vel.x != 0.0 || vel.y != 0.0) {
      const double th = heading(post.center - pos);
      vel = rotate(vel, -th);
      vel.x = -vel.x;
      vel = rotate(vel, th);
    }
    post = nearest_post(pos, lim.size, sp);
    hit_post = true;
  }

  // Crossing a post during the move: reflect the remaining path at the entry point (elastic,
  // speed kept, heading of the reflected remainder).
  Vec2 new_pos = pos + vel;
  PostCircle second_post = nearest_post(new_pos, lim.size, sp);
  while (pos != new_pos) {
    bool second = false;
    std::optional<Vec2> inter = segment_circle_entry(pos, new_pos, post);
    if (!inter && post != second_post) {
      inter = segment_circle_entry(pos, new_pos, second_post);
      second = inter.has_value();
    }
    if (!inter) break;
    pos = *inter;
    Vec2 rem = new_pos - pos;
    const Vec2 to_center = (second ? second_post.center : post.center) - pos;
    // rcssserver quirk (object.cpp): the anti-stick nudge is fromPolar(EPS, th + 180.0) with th in
    // RADIANS, so it points 180 rad (not 180 deg) off the centre direction. It is 1e-10 m.
    pos += polar(kEps, heading(to_center) + 180.0);
    const double th = heading(to_center);
    rem = rotate(rem, -th);
    rem.x = -rem.x;
    rem = rotate(rem, th);
    new_pos = pos + rem;
    post = nearest_post(pos, lim.size, sp);
    second_post = nearest_post(new_pos, lim.size, sp);
    vel = polar(length(vel), heading(rem));
    hit_post = true;
  }

  pos = new_pos;
  vel *= lim.decay;
  accel = Vec2{};
  return hit_post;
}

void move_ball(BallState& ball, const ServerParams& sp, Rng& rng) {
  move_object_step(ball.pos, ball.vel, ball.accel, ball_limits(sp), sp, rng);
}

void move_player(PlayerState& p, const PlayerType& type, const ServerParams& sp, Rng& rng) {
  const MoveLimits lim = player_limits(type, sp, p.id.side, p.pos.y < 0.0);
  if (move_object_step(p.pos, p.vel, p.accel, lim, sp, rng)) p.collided_post = true;
}

}  // namespace unison::sim
