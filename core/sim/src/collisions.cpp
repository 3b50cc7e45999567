// Ball-player and player-player collisions: rcssserver Stadium::collisions, calcCollisionPos,
// calcBallCollisionPos and MPObject::collide/moveToCollisionPos/updateCollisionVel.

#include <array>
#include <cassert>
#include <cmath>
#include <vector>

#include "unison/sim/physics.hpp"

namespace unison::sim {

namespace {

// Per-object accumulator of separated positions within one pass.
struct Accum {
  Vec2 sum{};
  int count = 0;
  bool collided = false;  // over all passes: velocity *= -0.1 at the end
  void add(const Vec2& p) {
    sum += p;
    ++count;
    collided = true;
  }
  void apply(Vec2& pos) {
    if (count > 0) pos = sum / static_cast<double>(count);
    sum = Vec2{};
    count = 0;
  }
};

// calcCollisionPos: both objects pushed apart from their midpoint to (ra + rb)/2 + EPS each,
// growing by 0.01% while still overlapping (at most 10 times).
void separate(const Vec2& a, double ra, const Vec2& b, double rb, Accum& acc_a, Accum& acc_b, Rng& rng) {
  const Vec2 mid = (a + b) / 2.0;
  Vec2 mid2a = a - mid;
  Vec2 mid2b = b - mid;
  const double half = (ra + rb) / 2.0 + kEps;
  if (a == b || (length(a - mid) < kEps && length(b - mid) < kEps)) {
    // Exactly on top of each other: a random separation direction (0 with ZeroNoiseRng).
    const double a_ang = rng.uniform(-kPi, kPi);
    const double b_ang = normalize_angle_rad(a_ang + kPi);
    mid2a = polar(half, a_ang);
    mid2b = polar(half, b_ang);
  } else {
    mid2a *= half / std::max(length(mid2a), kEps);
    mid2b *= half / std::max(length(mid2b), kEps);
  }
  Vec2 apos = mid + mid2a;
  Vec2 bpos = mid + mid2b;
  const double dist2 = std::pow(ra + rb, 2);
  for (int count = 0; apos.dist2(bpos) < dist2 && count < 10; ++count) {
    mid2a *= (length(mid2a) * 1.0001) / std::max(length(mid2a), kEps);
    mid2b *= (length(mid2b) * 1.0001) / std::max(length(mid2b), kEps);
    apos = mid + mid2a;
    bpos = mid + mid2b;
  }
  acc_a.add(apos);
  acc_b.add(bpos);
}

}  // namespace

bool resolve_collisions(std::span<PlayerState> players, BallState& ball, std::span<const PlayerType> types,
                        const ServerParams& sp, PlayMode mode, std::optional<std::size_t> holder, Rng& rng) {
  const std::size_t n = players.size();
  std::array<Accum, 33> fixed{};
  std::vector<Accum> dynamic;
  Accum* acc = fixed.data();  // acc[0] = ball, acc[1 + i] = player i
  if (n + 1 > fixed.size()) {
    dynamic.resize(n + 1);
    acc = dynamic.data();
  }
  auto size_of = [&](const PlayerState& p) { return types[static_cast<std::size_t>(p.type_id)].player_size; };
  const double ball_r = sp.ball_size;

  bool any = false;
  bool col = false;
  int max_loop = 10;
  do {
    col = false;
    for (std::size_t i = 0; i < n; ++i) {
      PlayerState& p = players[i];
      if (!p.enabled || (holder && *holder == i)) continue;
      const double r = ball_r + size_of(p);
      if (ball.pos.dist2(p.pos) < std::pow(r, 2)) {
        col = true;
        p.collided_ball = true;
        if (mode == PlayMode::PlayOn) {
          separate(ball.pos, ball_r, p.pos, size_of(p), acc[0], acc[1 + i], rng);
        } else {
          // Outside play_on the ball stays where it is and only the player is pushed out
          // (Stadium::calcBallCollisionPos); the ball still "collides" (velocity * -0.1).
          Vec2 b2p;
          if (ball.pos == p.pos) {
            b2p = polar(r + kEps, rng.uniform(-kPi, kPi));
          } else {
            b2p = p.pos - ball.pos;
            b2p *= (r + kEps) / std::max(length(b2p), kEps);
          }
          acc[0].add(ball.pos);
          acc[1 + i].add(ball.pos + b2p);
        }
      }
    }
    for (std::size_t i = 0; i + 1 < n; ++i) {
      for (std::size_t j = i + 1; j < n; ++j) {
        PlayerState& a = players[i];
        PlayerState& b = players[j];
        if (!a.enabled || !b.enabled) continue;
        if (a.pos.dist2(b.pos) < std::pow(size_of(a) + size_of(b), 2)) {
          col = true;
          a.collided_player = true;
          b.collided_player = true;
          separate(a.pos, size_of(a), b.pos, size_of(b), acc[1 + i], acc[1 + j], rng);
        }
      }
    }
    acc[0].apply(ball.pos);
    for (std::size_t i = 0; i < n; ++i) acc[1 + i].apply(players[i].pos);
    any = any || col;
    --max_loop;
  } while (col && max_loop > 0);

  if (acc[0].collided) ball.vel *= -0.1;
  for (std::size_t i = 0; i < n; ++i)
    if (acc[1 + i].collided) players[i].vel *= -0.1;
  return any;
}

}  // namespace unison::sim
