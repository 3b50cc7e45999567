#include "unison/server/coach_view.hpp"

#include <cmath>

#include "unison/protocol/number.hpp"

namespace unison::server {

BallPosition ball_position(const ServerParams& sp, Vec2 b) {
  constexpr double kLength = ServerParams::kPitchLength;
  constexpr double kWidth = ServerParams::kPitchWidth;
  constexpr double kDepth = ServerParams::kGoalDepth;
  // A box of goal_depth x (goal_width + post radius) centred behind each goal line, moved out by
  // one ball size (rcssserver's RArea: inside when within half the size of the centre).
  const double goal_cx = (kLength + kDepth) * 0.5 + sp.ball_size;
  const double goal_half_w = (sp.goal_width + ServerParams::kGoalPostRadius) * 0.5;
  auto in_box = [&](double cx, double cy, double half_x, double half_y) {
    return std::fabs(b.x - cx) <= half_x && std::fabs(b.y - cy) <= half_y;
  };
  if (in_box(-goal_cx, 0.0, kDepth * 0.5, goal_half_w)) return BallPosition::GoalLeft;
  if (in_box(goal_cx, 0.0, kDepth * 0.5, goal_half_w)) return BallPosition::GoalRight;
  // NaN/inf positions are outside every box (E2b.014: a ball at inf is out_of_field).
  if (!in_box(0.0, 0.0, kLength * 0.5 + sp.ball_size, kWidth * 0.5 + sp.ball_size))
    return BallPosition::OutOfField;
  return BallPosition::InField;
}

std::string_view to_string(BallPosition b) {
  switch (b) {
    case BallPosition::InField: return "in_field";
    case BallPosition::GoalLeft: return "goal_l";
    case BallPosition::GoalRight: return "goal_r";
    case BallPosition::OutOfField: return "out_of_field";
  }
  return "in_field";
}

namespace {

/// rcssserver passes degrees to an `int` parameter: truncation toward zero.
double int_deg(Angle a) { return std::trunc(a.deg()); }

}  // namespace

protocol::SeeGlobal make_see_global(const Match& m, bool look, int version,
                                    const std::function<std::optional<double>(PlayerId)>& pointing) {
  protocol::SeeGlobal g;
  g.time = m.time();
  g.look = look;
  auto goal = [&](const char* id, double x) {
    protocol::GlobalObject o;
    o.name.kind = protocol::ObjectKind::Goal;
    o.name.id = id;
    o.x = x;
    o.y = 0.0;
    g.objects.push_back(o);
  };
  goal("r", ServerParams::kPitchLength / 2.0);
  goal("l", -ServerParams::kPitchLength / 2.0);
  protocol::GlobalObject ball;
  ball.name.kind = protocol::ObjectKind::Ball;
  ball.x = m.ball().pos.x;
  ball.y = m.ball().pos.y;
  ball.vx = m.ball().vel.x;
  ball.vy = m.ball().vel.y;
  g.objects.push_back(ball);
  for (const PlayerState& p : m.players()) {
    if (!p.enabled) continue;
    protocol::GlobalObject o;
    o.name.kind = protocol::ObjectKind::Player;
    o.name.team = m.team(p.id.side).name;
    o.name.unum = p.id.unum;
    o.name.goalie = p.goalie;
    o.x = p.pos.x;
    o.y = p.pos.y;
    o.vx = p.vel.x;
    o.vy = p.vel.y;
    o.body = int_deg(p.body);
    o.neck = int_deg(p.neck);
    const bool tackling = p.tackle_cycles > 0;
    // (look) uses the v8 serializer: pointing direction and "t" only. see_global: v8 "t",
    // v13+ "t" else "k"; v14+ (SerializerCoachStdv14) also "f" after neither (foul charged; not
    // for a pointing player) and the card "r"/"y".
    if (version >= 8) {
      if (pointing) {
        if (auto d = pointing(p.id)) o.point_dir = *d;
      }
      o.tackle = tackling;
      if (!look && version >= 13) o.kick = !tackling && p.last.kicked;
      if (!look && version >= 14) {
        o.foul = !o.point_dir && !o.tackle && !o.kick && p.foul_cycles > 0;
        const int cards = m.discipline(p.id).cards;
        o.card = cards >= 2   ? protocol::Card::Red
                 : cards == 1 ? protocol::Card::Yellow
                              : protocol::Card::None;
      }
    }
    g.objects.push_back(o);
  }
  return g;
}

std::string serialize_global_view(const Match& m, bool look, int version,
                                  const std::function<std::optional<double>(PlayerId)>& pointing) {
  if (version >= 7)
    return protocol::to_string(protocol::ServerMessage{make_see_global(m, look, version, pointing)});
  // Protocol 1-6 (SerializerCoachStdv1): long names, body and neck before the velocity.
  std::string out = look ? "(ok look " : "(see ";
  protocol::append_int(out, m.time());
  auto num = [&](double v) {
    out += ' ';
    protocol::append_number(out, v);
  };
  out += " ((goal r)";
  num(ServerParams::kPitchLength / 2.0);
  num(0.0);
  out += ") ((goal l)";
  num(-ServerParams::kPitchLength / 2.0);
  num(0.0);
  out += ") ((ball)";
  num(m.ball().pos.x);
  num(m.ball().pos.y);
  num(m.ball().vel.x);
  num(m.ball().vel.y);
  out += ')';
  for (const PlayerState& p : m.players()) {
    if (!p.enabled) continue;
    out += " ((player ";
    out += m.team(p.id.side).name;
    out += ' ';
    protocol::append_int(out, p.id.unum);
    if (p.goalie) out += " goalie";
    out += ')';
    num(p.pos.x);
    num(p.pos.y);
    num(int_deg(p.body));
    num(int_deg(p.neck));
    num(p.vel.x);
    num(p.vel.y);
    out += ')';
  }
  out += ')';
  return out;
}

}  // namespace unison::server
