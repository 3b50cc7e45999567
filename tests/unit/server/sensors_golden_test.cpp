// The sensor recordings of fixtures/rcssserver-19/golden/sensors (README.txt there): three runs of
// 600 scripted cycles (v18 quantisation noise, v19 with (gaussian_see), v19 without), trainer + 6
// players, the observer l1 with fullstate so that the ground truth is in the same stream.
//
// Each run's client commands are replayed against our Server (test_support::replay_on_server, the
// mechanism of golden_replay_test). Movement noise is on and rcssserver seeds with time(0), so our
// trajectory is not the recorded one; therefore every stream (the real server's and ours) is first
// checked against ITS OWN ground truth (the observer's (fullstate T) received with (see T)), and
// the two streams are then compared with each other:
//  1. the cycles that carry a (see) are identical;
//  2. per stream, every object whose visibility the ground truth decides (see "Margins" below) is
//     present, under the expected name (flag / (F); ball / (B); player with team+unum / team only /
//     (P); line) and with the expected fields (dist, dir, dist_chg dir_chg, body head, point dir,
//     t/k markers); nothing else is present. The real stream passing this check validates the
//     model of rcssserver's visualsenderplayer.cpp the test encodes;
//  3. per cycle present in both, the objects that both ground truths decide the same way have the
//     same name form and field structure in both sees;
//  4. number format per mode: quantisation prints every distance in 0.1 steps; Gaussian noise
//     prints flag/ball/player distances unquantised (lines stay in 0.1 steps), Gaussian dist_chg
//     in 0.01 steps; dir_chg in 0.1 steps;
//  5. the observation error (observed minus true, from the fullstate of the same stream) per
//     object class (flags incl. goals, lines, ball, players): mean and std of the relative distance
//     error and of the direction error, and a two-sample Kolmogorov-Smirnov test real vs ours
//     that must not reject at alpha = 0.001 (7 tests per run, 21 in all: a family-wise level of
//     ~2%; the line directions are not independent samples and are held to the exact rounding
//     bound instead, see run()); every direction within 0.5 deg (+ground-truth digits) of the true;
//  6. (sense_body): against its own fullstate (stamina, effort, speed, head angle) and between the
//     streams (view mode, every command count, head angle, effort identical; stamina and speed
//     within the movement noise).
//
// Margins (the ground truth has 6 significant digits): a direction within 0.1 deg of the cone
// edge, a distance within 0.01 m of visible_distance, and a distance whose noisy value may fall on
// either side of a far/too_far threshold (unum, dist_chg of ball and flags: rcssserver draws them
// with the NOISY distance) are "undecided" and only counted. The noise bound is 5 sigma of the
// Gaussian model, or the largest quantisation error (log-quantisation half-step of the distance and
// of the focus distance, plus the 0.1 rounding). A line is undecided when the view axis meets the
// pitch boundary within 0.5 m of a corner or is within 0.5 deg of parallel to it.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <numbers>
#include <optional>
#include <set>
#include <string>
#include <variant>
#include <vector>

#include "unison/geom/vec2.hpp"
#include "unison/model/pitch.hpp"
#include "unison/protocol/server_messages.hpp"
#include "unison/test_support/fixture_trace.hpp"
#include "unison/test_support/server_replay.hpp"

namespace unison::server {
namespace {

using test_support::TraceLine;

const std::string kDir = std::string(UNISON_FIXTURES_DIR) + "/rcssserver-19/golden/sensors/";

// rcssserver defaults of the recordings (server::*, player type 0; the runs never change them).
constexpr double kVisibleDistance = 3.0;
constexpr double kFar = 20.0, kTooFar = 40.0;  // unum, ball_vel, flag_chg far / too_far lengths
constexpr double kMaxObservation = 125.096;
constexpr double kQStep = 0.1, kQStepL = 0.01;
constexpr double kDistNoise = 0.0125,
                 kLandNoise = 0.00125;  // dist_noise_rate, land_dist_noise_rate (and focus_*)
constexpr double kConeMargin = 0.1, kCloseMargin = 0.01, kLineMargin = 0.5;
constexpr double kKsAlpha = 0.001;

double norm_deg(double a) {
  a = std::fmod(a, 360.0);
  if (a > 180.0) a -= 360.0;
  if (a <= -180.0) a += 360.0;
  return a;
}
double deg_of(Vec2 v) { return std::atan2(v.y, v.x) * 180.0 / std::numbers::pi; }

// ------------------------------------------------------------------ one stream of the observer

struct Stream {
  std::map<Cycle, protocol::See> see;
  std::map<Cycle, protocol::SenseBody> body;
  std::map<Cycle, protocol::Fullstate> full;
  std::string error;
};

void add_message(Stream& s, const std::string& text) {
  if (!text.starts_with("(see ") && !text.starts_with("(sense_body ") && !text.starts_with("(fullstate "))
    return;
  auto m = protocol::parse_server_message(text, 19);
  if (!m) {
    if (s.error.empty()) s.error = "unreadable: " + text.substr(0, 80) + ": " + m.error().to_string();
    return;
  }
  if (auto* x = std::get_if<protocol::See>(&*m)) s.see[x->time] = std::move(*x);
  if (auto* x = std::get_if<protocol::SenseBody>(&*m)) s.body[x->time] = std::move(*x);
  if (auto* x = std::get_if<protocol::Fullstate>(&*m)) s.full[x->time] = std::move(*x);
}

// ------------------------------------------------------------------ the ground truth of one cycle

enum class Tri { No, Yes, Maybe };
Tri tri(bool yes, bool no) { return yes ? Tri::Yes : no ? Tri::No : Tri::Maybe; }

struct Observer {
  Vec2 pos{}, vel{};
  double head = 0.0;   // [deg global]
  double half = 60.0;  // [deg] half view width
  Vec2 focus{};
  bool gaussian = false;
};

/// What the ground truth predicts for one object.
struct Expect {
  enum class Where { Absent, Close, Seen, Undecided } where = Where::Absent;
  Tri chg = Tri::No;  // dist_chg dir_chg (players: and unum, body, head)
  double dist = 0.0;  // true distance [m]
  double dir = 0.0;   // true direction relative to the head [deg]
};

/// The largest observation error of a distance d with focus distance fd.
double noise_bound(const Observer& o, double d, double fd, bool landmark) {
  if (o.gaussian) return 5.0 * (landmark ? kLandNoise : kDistNoise) * (d + fd) + 0.05;
  const double q = landmark ? kQStepL : kQStep;
  return (std::exp(q / 2.0) - 1.0) * (d + fd) / 2.0 + 0.11;
}

Expect expect_point(const Observer& o, Vec2 p, bool landmark, double max_obs) {
  Expect e;
  const Vec2 rel = p - o.pos;
  e.dist = rel.length();
  e.dir = norm_deg(deg_of(rel) - o.head);
  const double a = std::fabs(e.dir);
  const bool in = a < o.half - kConeMargin && e.dist < max_obs;
  const bool out = a > o.half + kConeMargin;
  const bool close = e.dist <= kVisibleDistance - kCloseMargin;
  const bool far = e.dist > kVisibleDistance + kCloseMargin;
  if (in) {
    e.where = Expect::Where::Seen;
  } else if (out && close) {
    e.where = Expect::Where::Close;
  } else if (out && far) {
    e.where = Expect::Where::Absent;
  } else {
    e.where = Expect::Where::Undecided;
  }
  const double b = noise_bound(o, e.dist, p.dist(o.focus), landmark);
  e.chg = tri(e.dist + b <= kFar, e.dist - b >= kTooFar);
  return e;
}

/// The line as rcssserver's sendLine() sees it (outward normal, flipped when the observer is
/// outside; the view axis must cross the line within the pitch): true distance and direction.
struct LineTruth {
  bool visible = false, undecided = false;
  double dist = 0.0, dir = 0.0;
};
LineTruth line_truth(const Observer& o, const Landmark& lm) {
  LineTruth t;
  const bool vert = lm.name == "l l" || lm.name == "l r";
  const double c = vert ? lm.pos.x : lm.pos.y;
  const double self = vert ? o.pos.x : o.pos.y;
  double normal = vert ? (c < 0 ? 180.0 : 0.0) : (c < 0 ? -90.0 : 90.0);
  if ((c < 0 && self < c) || (c > 0 && self > c)) normal = norm_deg(normal + 180.0);
  const double s = norm_deg(normal - o.head);
  if (std::fabs(s) >= 90.0 + kLineMargin) return t;
  const double p2l = c - self;
  const double ray = o.head * std::numbers::pi / 180.0;
  // where the view axis meets the line's coordinate (ray parameter along the head direction)
  const double comp = vert ? std::cos(ray) : std::sin(ray);
  const double along = std::fabs(comp) < 1e-9 ? 1e9 : p2l / comp;
  const double other = (vert ? o.pos.y : o.pos.x) + along * (vert ? std::sin(ray) : std::cos(ray));
  const double lim = vert ? Pitch::kHalfWidth : Pitch::kHalfLength;
  const bool near_edge =
      std::fabs(std::fabs(other) - lim) < kLineMargin || std::fabs(std::fabs(s) - 90.0) < kLineMargin;
  const bool crosses = along > 0 && std::fabs(other) <= lim;
  t.visible = crosses;
  t.undecided = near_edge;
  t.dist = std::fabs(p2l / std::cos(s * std::numbers::pi / 180.0));
  t.dir = s > 0 ? s - 90.0 : s + 90.0;
  return t;
}

// ------------------------------------------------------------------ the check of one stream

struct Form {
  bool dist = false, chg = false, bodyhead = false, point = false, tackle = false, kick = false;
  bool operator==(const Form&) const = default;
};
Form form_of(const protocol::SeenObject& s) {
  return Form{s.dist.has_value(), s.dist_chg.has_value(),
              s.body.has_value(), s.point_dir.has_value(),
              s.tackle,           s.kick};
}
std::string form_str(const Form& f) {
  std::string r;
  r += f.dist ? "d" : "-";
  r += f.chg ? "c" : "-";
  r += f.bodyhead ? "b" : "-";
  r += f.point ? "p" : "-";
  r += f.tackle ? "t" : f.kick ? "k" : "-";
  return r;
}

struct Samples {
  std::vector<double> rel_dist, dir;
};
enum Cls { kFlag, kLine, kBall, kPlayer, kNumCls };
const char* const kClsName[kNumCls] = {"flags", "lines", "ball", "players"};

struct Check {
  int sees = 0, objects = 0, decided = 0, undecided = 0;
  std::vector<std::string> mismatches;
  Samples samples[kNumCls];
  // number format: distances on the 0.1 grid / off it, per class; dist_chg on the 0.01 grid
  int dist_on_grid[kNumCls] = {}, dist_off_grid[kNumCls] = {};
  int chg_on_001 = 0, chg_off_001 = 0, dirchg_off_01 = 0;
  int point_dirs = 0, tackle_marks = 0, kick_marks = 0, close_objects = 0;  // seen forms, counted
  // per cycle: identity -> "where/form" signature of the decided objects (for the cross check)
  std::map<Cycle, std::map<std::string, std::string>> decided_sig;
  void bad(const std::string& s) {
    if (mismatches.size() < 30) mismatches.push_back(s);
  }
};

bool on_grid(double v, double q) { return std::fabs(v / q - std::rint(v / q)) < 1e-6; }

std::string player_key(Side side, Unum u) { return std::string(1, side_char(side)) + std::to_string(u); }

void check_see(const std::string& team_l, const std::string& team_r, const protocol::Fullstate& fs,
               const protocol::SenseBody& sb, const protocol::See& see, bool gaussian, Check& ck) {
  const auto me = std::find_if(fs.players.begin(), fs.players.end(), [](const protocol::FullstatePlayer& p) {
    return p.side == Side::Left && p.unum == 1;
  });
  if (me == fs.players.end()) return ck.bad("no observer in fullstate " + std::to_string(fs.time));
  Observer o;
  o.pos = {me->x, me->y};
  o.vel = {me->vx, me->vy};
  o.head = me->body + me->neck;
  o.half = (sb.view_width == ViewWidth::Narrow   ? 60.0
            : sb.view_width == ViewWidth::Normal ? 120.0
                                                 : 180.0) /
           2.0;
  o.focus = o.pos + Vec2::polar(sb.focus_point_dist.value_or(0.0),
                                Angle::deg(o.head + sb.focus_point_dir.value_or(0.0)));
  o.gaussian = gaussian;
  ++ck.sees;
  const std::string at = "see " + std::to_string(see.time) + ": ";
  std::vector<bool> used(see.objects.size(), false);
  auto& sig = ck.decided_sig[see.time];
  ck.objects += static_cast<int>(see.objects.size());

  for (std::size_t i = 0; i < see.objects.size(); ++i) {
    const auto& s = see.objects[i];
    if (s.dist) {
      const int c = s.name.kind == protocol::ObjectKind::Line     ? kLine
                    : s.name.kind == protocol::ObjectKind::Ball   ? kBall
                    : s.name.kind == protocol::ObjectKind::Player ? kPlayer
                                                                  : kFlag;
      (on_grid(*s.dist, 0.1) ? ck.dist_on_grid : ck.dist_off_grid)[c]++;
    }
    ck.point_dirs += s.point_dir ? 1 : 0;
    ck.tackle_marks += s.tackle ? 1 : 0;
    ck.kick_marks += s.kick ? 1 : 0;
    ck.close_objects += s.name.out_of_view ? 1 : 0;
    if (s.dist_chg) {
      (on_grid(*s.dist_chg, 0.01) ? ck.chg_on_001 : ck.chg_off_001)++;
      if (!on_grid(s.dir_chg.value_or(0.0), 0.1)) ++ck.dirchg_off_01;
    }
  }
  // A decided object: remembered with what was expected, so that the cross check compares only
  // objects both ground truths expect the same way.
  auto decide = [&](const std::string& id, const std::string& want, bool decided, const std::string& got) {
    if (!decided) {
      ++ck.undecided;
      return;
    }
    ++ck.decided;
    sig[id] = want + " => " + got;
  };

  // Flags and goals.
  int close_flags_expected = 0, close_flags_undecided = 0;
  for (const Landmark& lm : flags()) {
    const Expect e = expect_point(o, lm.pos, true, kMaxObservation);
    const std::string id(lm.name);
    std::optional<std::size_t> hit;
    for (std::size_t i = 0; i < see.objects.size(); ++i) {
      const auto& s = see.objects[i];
      if (used[i] || s.name.out_of_view) continue;
      if ((s.name.kind == protocol::ObjectKind::Flag && id.starts_with("f ") && "f " + s.name.id == id) ||
          (s.name.kind == protocol::ObjectKind::Goal && id.starts_with("g ") && "g " + s.name.id == id)) {
        hit = i;
        break;
      }
    }
    if (hit) used[*hit] = true;
    if (e.where == Expect::Where::Close) ++close_flags_expected;
    if (e.where == Expect::Where::Undecided) ++close_flags_undecided;
    if (hit) {
      const auto& s = see.objects[*hit];
      if (s.dist) {
        ck.samples[kFlag].rel_dist.push_back((*s.dist - e.dist) / e.dist);
        ck.samples[kFlag].dir.push_back(norm_deg(s.dir - e.dir));
      }
    }
    const Form f = hit ? form_of(see.objects[*hit]) : Form{};
    const std::string got = hit ? "seen " + form_str(f) : "absent";
    if (e.where == Expect::Where::Seen) {
      const bool dec = e.chg != Tri::Maybe;
      const Form want{true, e.chg == Tri::Yes, false, false, false, false};
      if (dec && (!hit || !(f == want)))
        ck.bad(at + id + " expected seen " + form_str(want) + ", got " + got);
      decide(id, "seen " + form_str(want), dec, got);
    } else if (e.where == Expect::Where::Undecided) {
      ++ck.undecided;
    } else {
      if (hit) ck.bad(at + id + " not expected by name, got " + got);
      decide(id, "absent", true, got);
    }
  }
  int close_flags_got = 0;
  for (std::size_t i = 0; i < see.objects.size(); ++i) {
    const auto& s = see.objects[i];
    if (s.name.out_of_view &&
        (s.name.kind == protocol::ObjectKind::Flag || s.name.kind == protocol::ObjectKind::Goal)) {
      used[i] = true;
      ++close_flags_got;
      if (!(form_of(s) == Form{true, false, false, false, false, false}))
        ck.bad(at + "(F) with form " + form_str(form_of(s)));
    }
  }
  if (close_flags_undecided == 0) {
    ++ck.decided;
    // keyed by the expected count: compared across the streams only when both expect as many
    sig["(F)"] = std::to_string(close_flags_expected) + " => " + std::to_string(close_flags_got);
    if (close_flags_got != close_flags_expected)
      ck.bad(at + std::to_string(close_flags_expected) + " (F)/(G) expected, got " +
             std::to_string(close_flags_got));
  } else {
    ++ck.undecided;
  }

  // Ball.
  {
    const Expect e = expect_point(o, {fs.ball_x, fs.ball_y}, false, kMaxObservation);
    std::optional<std::size_t> hit;
    for (std::size_t i = 0; i < see.objects.size(); ++i)
      if (see.objects[i].name.kind == protocol::ObjectKind::Ball) hit = i;
    if (hit) used[*hit] = true;
    const protocol::SeenObject* s = hit ? &see.objects[*hit] : nullptr;
    if (s && s->dist && e.dist > 0.01) {
      ck.samples[kBall].rel_dist.push_back((*s->dist - e.dist) / e.dist);
      ck.samples[kBall].dir.push_back(norm_deg(s->dir - e.dir));
    }
    const std::string got =
        s ? std::string(s->name.out_of_view ? "close " : "seen ") + form_str(form_of(*s)) : "absent";
    bool dec = true;
    std::string want;
    if (e.where == Expect::Where::Seen) {
      dec = e.chg != Tri::Maybe;
      want = "seen " + form_str(Form{true, e.chg == Tri::Yes, false, false, false, false});
    } else if (e.where == Expect::Where::Close) {
      want = "close " + form_str(Form{true, false, false, false, false, false});
    } else if (e.where == Expect::Where::Absent) {
      want = "absent";
    } else {
      dec = false;
    }
    if (dec && got != want) ck.bad(at + "ball expected " + want + ", got " + got);
    decide("b", want, dec, got);
  }

  // Players (the observer excluded). Named ones by team and number; the others ((p "team"),
  // (P)) are assigned greedily by the smallest direction + relative distance difference, within
  // 2 deg (and of the same team for (p "team")).
  std::vector<const protocol::FullstatePlayer*> others;
  for (const auto& q : fs.players)
    if (!(q.side == Side::Left && q.unum == 1)) others.push_back(&q);
  std::vector<Expect> pe;
  std::vector<std::optional<std::size_t>> phit(others.size());
  for (std::size_t k = 0; k < others.size(); ++k) {
    const auto& q = *others[k];
    pe.push_back(expect_point(o, {q.x, q.y}, false, kMaxObservation));
    const std::string& team = q.side == Side::Left ? team_l : team_r;
    for (std::size_t i = 0; i < see.objects.size() && !phit[k]; ++i) {
      const auto& s = see.objects[i];
      if (!used[i] && s.name.kind == protocol::ObjectKind::Player && s.name.team == team &&
          s.name.unum == q.unum) {
        phit[k] = i;
        used[i] = true;
      }
    }
  }
  {
    struct Pair {
      double cost;
      std::size_t k, i;
    };
    std::vector<Pair> pairs;
    for (std::size_t k = 0; k < others.size(); ++k) {
      if (phit[k]) continue;
      const std::string& team = others[k]->side == Side::Left ? team_l : team_r;
      for (std::size_t i = 0; i < see.objects.size(); ++i) {
        const auto& s = see.objects[i];
        if (used[i] || s.name.kind != protocol::ObjectKind::Player || s.name.unum || !s.dist) continue;
        if (!s.name.out_of_view && s.name.team != team) continue;
        const double dd = std::fabs(norm_deg(s.dir - pe[k].dir));
        if (dd <= 2.0)
          pairs.push_back({dd + 10.0 * std::fabs(*s.dist - pe[k].dist) / std::max(pe[k].dist, 0.1), k, i});
      }
    }
    std::sort(pairs.begin(), pairs.end(), [](const Pair& a, const Pair& b) { return a.cost < b.cost; });
    for (const Pair& pr : pairs)
      if (!phit[pr.k] && !used[pr.i]) {
        phit[pr.k] = pr.i;
        used[pr.i] = true;
      }
  }
  for (std::size_t k = 0; k < others.size(); ++k) {
    const auto& q = *others[k];
    const Expect& e = pe[k];
    const std::optional<std::size_t> hit = phit[k];
    const protocol::SeenObject* s = hit ? &see.objects[*hit] : nullptr;
    if (s && s->dist) {
      ck.samples[kPlayer].rel_dist.push_back((*s->dist - e.dist) / e.dist);
      ck.samples[kPlayer].dir.push_back(norm_deg(s->dir - e.dir));
    }
    const std::string got = !s                    ? "absent"
                            : s->name.out_of_view ? "close " + form_str(form_of(*s))
                            : s->name.unum        ? "unum " + form_str(form_of(*s))
                                                  : "team " + form_str(form_of(*s));
    const bool pointing = q.point_dist.has_value();
    const bool tk = q.tackle, kk = !q.tackle && q.kick;
    bool dec = true;
    std::string want;
    if (e.where == Expect::Where::Seen) {
      dec = e.chg != Tri::Maybe;
      want = e.chg == Tri::Yes ? "unum " + form_str(Form{true, true, true, pointing, tk, kk})
                               : "team " + form_str(Form{true, false, false, pointing, tk, kk});
    } else if (e.where == Expect::Where::Close) {
      want = "close " + form_str(Form{true, false, false, false, false, false});
    } else if (e.where == Expect::Where::Absent) {
      want = "absent";
    } else {
      dec = false;
    }
    if (dec && got != want) ck.bad(at + player_key(q.side, q.unum) + " expected " + want + ", got " + got);
    decide(player_key(q.side, q.unum), want, dec, got);
  }

  // Lines.
  for (const Landmark& lm : lines()) {
    const LineTruth t = line_truth(o, lm);
    std::optional<std::size_t> hit;
    for (std::size_t i = 0; i < see.objects.size(); ++i)
      if (see.objects[i].name.kind == protocol::ObjectKind::Line && "l " + see.objects[i].name.id == lm.name)
        hit = i;
    if (hit) used[*hit] = true;
    const protocol::SeenObject* s = hit ? &see.objects[*hit] : nullptr;
    if (s && s->dist && t.visible) {
      ck.samples[kLine].rel_dist.push_back((*s->dist - t.dist) / t.dist);
      ck.samples[kLine].dir.push_back(norm_deg(s->dir - t.dir));
    }
    const std::string got = s ? "seen " + form_str(form_of(*s)) : "absent";
    const std::string want =
        t.visible ? "seen " + form_str(Form{true, false, false, false, false, false}) : "absent";
    if (!t.undecided && got != want) ck.bad(at + std::string(lm.name) + " expected " + want + ", got " + got);
    decide(std::string(lm.name), want, !t.undecided, got);
  }
  for (std::size_t i = 0; i < see.objects.size(); ++i)
    if (!used[i])
      ck.bad(at + "unexpected object #" + std::to_string(i) + " dist " +
             std::to_string(see.objects[i].dist.value_or(-1)) + " dir " + std::to_string(see.objects[i].dir));
}

// ------------------------------------------------------------------ statistics

struct Moments {
  double mean = 0.0, sd = 0.0;
};
Moments moments(const std::vector<double>& v) {
  Moments m;
  if (v.empty()) return m;
  for (double x : v) m.mean += x;
  m.mean /= static_cast<double>(v.size());
  for (double x : v) m.sd += (x - m.mean) * (x - m.mean);
  m.sd = v.size() > 1 ? std::sqrt(m.sd / static_cast<double>(v.size() - 1)) : 0.0;
  return m;
}

/// Two-sample Kolmogorov-Smirnov: D = sup |F1 - F2| and the asymptotic p-value
/// Q_KS(lambda), lambda = (sqrt(Ne) + 0.12 + 0.11 / sqrt(Ne)) D, Ne = n1 n2 / (n1 + n2)
/// (Stephens' small-sample correction). Ties are stepped over together.
struct Ks {
  double d = 0.0, p = 1.0;
};
Ks ks_two_sample(std::vector<double> a, std::vector<double> b) {
  Ks r;
  if (a.empty() || b.empty()) return r;
  std::sort(a.begin(), a.end());
  std::sort(b.begin(), b.end());
  const double na = static_cast<double>(a.size()), nb = static_cast<double>(b.size());
  std::size_t i = 0, j = 0;
  while (i < a.size() && j < b.size()) {
    const double x = std::min(a[i], b[j]);
    while (i < a.size() && a[i] <= x) ++i;
    while (j < b.size() && b[j] <= x) ++j;
    r.d = std::max(r.d, std::fabs(static_cast<double>(i) / na - static_cast<double>(j) / nb));
  }
  const double ne = std::sqrt(na * nb / (na + nb));
  const double lambda = (ne + 0.12 + 0.11 / ne) * r.d;
  double q = 0.0;
  for (int k = 1; k <= 100; ++k) {
    const double term = 2.0 * ((k % 2) ? 1.0 : -1.0) * std::exp(-2.0 * k * k * lambda * lambda);
    q += term;
    if (std::fabs(term) < 1e-12) break;
  }
  r.p = lambda < 0.2 ? 1.0 : std::clamp(q, 0.0, 1.0);
  return r;
}

// ------------------------------------------------------------------ one run

struct RunResult {
  Check real, ours;
};

void run(const std::string& name, bool gaussian) {
  const auto trace = test_support::read_fixture_trace(kDir + name + ".txt.gz");
  ASSERT_TRUE(trace) << trace.error().to_string();
  const std::string cmd = test_support::trace_server_cmd(*trace);
  auto opt = test_support::golden_server_options(cmd);
  ASSERT_TRUE(opt) << cmd << ": " << opt.error().to_string();

  // The real stream: l1's messages from the first scripted cycle on.
  Stream real, ours;
  bool scripted = false;
  for (const TraceLine& l : *trace) {
    if (l.kind == TraceLine::Kind::Comment && l.text.starts_with("BEGIN scripted")) scripted = true;
    if (scripted && l.kind == TraceLine::Kind::FromServer && l.client == "l1") add_message(real, l.text);
  }
  ASSERT_TRUE(real.error.empty()) << real.error;
  const test_support::ServerReplay replay = test_support::replay_on_server(*trace, *opt);
  const auto it = replay.received.find("l1");
  ASSERT_TRUE(it != replay.received.end());
  for (const auto& m : it->second)
    if (m.cycles_after_begin >= 1) add_message(ours, m.text);  // from the step of the setup cycle on
  ASSERT_TRUE(ours.error.empty()) << ours.error;
  ASSERT_FALSE(real.see.empty());
  const Cycle first = real.see.begin()->first, last = real.see.rbegin()->first;

  // 1. the cycles with a see.
  std::set<Cycle> real_t, ours_t;
  for (const auto& [t, s] : real.see) real_t.insert(t);
  for (const auto& [t, s] : ours.see)
    if (t >= first && t <= last) ours_t.insert(t);
  std::vector<Cycle> only_real, only_ours;
  std::set_difference(real_t.begin(), real_t.end(), ours_t.begin(), ours_t.end(),
                      std::back_inserter(only_real));
  std::set_difference(ours_t.begin(), ours_t.end(), real_t.begin(), real_t.end(),
                      std::back_inserter(only_ours));
  EXPECT_TRUE(only_real.empty() && only_ours.empty())
      << name << ": " << only_real.size()
      << " sees only in the recording (first T=" << (only_real.empty() ? -1 : only_real[0]) << "), "
      << only_ours.size() << " only ours (first T=" << (only_ours.empty() ? -1 : only_ours[0]) << ")";

  // 2. each stream against its own ground truth.
  RunResult r;
  auto check_stream = [&](const Stream& st, Check& ck) {
    for (const auto& [t, see] : st.see) {
      if (t < first || t > last) continue;
      const auto f = st.full.find(t);
      const auto b = st.body.find(t);
      if (f == st.full.end() || b == st.body.end()) {
        ck.bad("see " + std::to_string(t) + " without fullstate/sense_body of the same cycle");
        continue;
      }
      check_see("GoldL", "GoldR", f->second, b->second, see, gaussian, ck);
    }
  };
  check_stream(real, r.real);
  check_stream(ours, r.ours);

  // 3. the cross check.
  int cross_compared = 0, cross_equal = 0, cross_diverged = 0;
  std::vector<std::string> cross_bad;
  for (const auto& [t, a] : r.real.decided_sig) {
    const auto bt = r.ours.decided_sig.find(t);
    if (bt == r.ours.decided_sig.end()) continue;
    for (const auto& [id, sa] : a) {
      const auto sb = bt->second.find(id);
      if (sb == bt->second.end()) {
        ++cross_diverged;  // decided in one stream only (the trajectories differ)
        continue;
      }
      const auto want_of = [](const std::string& sig) { return sig.substr(0, sig.find(" => ")); };
      if (want_of(sa) != want_of(sb->second)) {
        // Both decided, but the two ground truths expect different things (seen in one, absent
        // in the other; the velocity information on either side of far/too_far): the
        // trajectories differ through the movement noise. Counted apart.
        ++cross_diverged;
        continue;
      }
      ++cross_compared;
      if (sa == sb->second) {
        ++cross_equal;
      } else if (cross_bad.size() < 20) {
        cross_bad.push_back("T=" + std::to_string(t) + " " + id + ": real " + sa + ", ours " + sb->second);
      }
    }
  }

  // 6. sense_body.
  int bodies = 0, body_bad = 0;
  double max_dstamina = 0.0, max_dspeed = 0.0;
  std::vector<std::string> body_msgs;
  auto self_body = [&](const Stream& st, const char* who) {
    for (const auto& [t, b] : st.body) {
      if (t < first || t > last) continue;
      const auto f = st.full.find(t);
      if (f == st.full.end()) continue;
      for (const auto& p : f->second.players) {
        if (p.side != Side::Left || p.unum != 1) continue;
        const double speed = std::hypot(p.vx, p.vy);
        const bool ok = std::fabs(b.stamina - p.stamina) < 0.51 && b.effort == p.effort &&
                        std::fabs(b.speed - speed) <= 0.0051 + 1e-5 &&
                        std::fabs(b.head_angle - std::rint(p.neck)) <= 1.0;
        if (!ok) {
          ++body_bad;
          if (body_msgs.size() < 10)
            body_msgs.push_back(std::string(who) + " sense_body " + std::to_string(t) +
                                " disagrees with its fullstate");
        }
      }
    }
  };
  self_body(real, "real");
  self_body(ours, "ours");
  for (const auto& [t, a] : real.body) {
    const auto bt = ours.body.find(t);
    if (bt == ours.body.end() || t < first || t > last) continue;
    const auto& b = bt->second;
    ++bodies;
    const bool same = a.view_quality == b.view_quality && a.view_width == b.view_width && a.kick == b.kick &&
                      a.dash == b.dash && a.turn == b.turn && a.say == b.say && a.turn_neck == b.turn_neck &&
                      a.catch_count == b.catch_count && a.move == b.move && a.change_view == b.change_view &&
                      a.change_focus == b.change_focus && a.arm.count == b.arm.count &&
                      a.focus_count == b.focus_count && a.tackle_count == b.tackle_count &&
                      a.head_angle == b.head_angle && a.effort == b.effort &&
                      a.focus_point_dist == b.focus_point_dist && a.focus_point_dir == b.focus_point_dir;
    max_dstamina = std::max(max_dstamina, std::fabs(a.stamina - b.stamina));
    max_dspeed = std::max(max_dspeed, std::fabs(a.speed - b.speed));
    if (!same) {
      ++body_bad;
      if (body_msgs.size() < 10)
        body_msgs.push_back("sense_body " + std::to_string(t) + ": real " +
                            protocol::to_string(protocol::ServerMessage{a}) + "\n      ours " +
                            protocol::to_string(protocol::ServerMessage{b}));
    }
  }

  // The arms in the fullstates (l2 points from cycle 100 for point_to_duration cycles): the same
  // cycles in both streams, with the target relative to the pointer's head in radians.
  int arm_cycles_real = 0, arm_cycles_ours = 0, arm_cycles_differ = 0;
  for (const auto& [t, fa] : real.full) {
    const auto fb = ours.full.find(t);
    if (fb == ours.full.end()) continue;
    auto pointing = [](const protocol::Fullstate& f) {
      int n = 0;
      for (const auto& p : f.players) n += p.point_dist ? 1 : 0;
      return n;
    };
    const int a = pointing(fa), b = pointing(fb->second);
    arm_cycles_real += a > 0;
    arm_cycles_ours += b > 0;
    arm_cycles_differ += a != b;
  }

  // The report.
  std::printf("\n== %s (%s): %zu sees recorded, %zu ours, %d/%d cycles with a see only real/ours\n",
              name.c_str(), gaussian ? "Gaussian noise" : "quantisation", real_t.size(), ours_t.size(),
              static_cast<int>(only_real.size()), static_cast<int>(only_ours.size()));
  for (const auto* ck : {&r.real, &r.ours})
    std::printf("   %-5s %4d sees %6d objects: %6d decided checks, %5d undecided (margins), %zu mismatches\n",
                ck == &r.real ? "real" : "ours", ck->sees, ck->objects, ck->decided, ck->undecided,
                ck->mismatches.size());
  std::printf(
      "   cross: %d objects decided alike in both streams compared, %d identical; %d diverged (decided in "
      "one "
      "stream only, or on different sides of the cone)\n",
      cross_compared, cross_equal, cross_diverged);
  std::printf("   %-8s %-6s %6s %9s %8s %8s %7s %6s | %-4s %6s %9s %8s %8s %7s %6s | %6s %8s %6s %8s\n",
              "class", "stream", "n", "mean rel", "sd rel", "mean dir", "sd dir", "max|d|", "", "n",
              "mean rel", "sd rel", "mean dir", "sd dir", "max|d|", "KS Dd", "p(dist)", "KS Da", "p(dir)");
  bool ks_ok = true;
  std::string ks_msg;
  double max_dir_err = 0.0;
  for (int c = 0; c < kNumCls; ++c) {
    const Samples& a = r.real.samples[c];
    const Samples& b = r.ours.samples[c];
    const Moments ad = moments(a.rel_dist), aa = moments(a.dir), bd = moments(b.rel_dist),
                  ba = moments(b.dir);
    const Ks kd = ks_two_sample(a.rel_dist, b.rel_dist), ka = ks_two_sample(a.dir, b.dir);
    auto max_abs = [](const std::vector<double>& v) {
      double m = 0.0;
      for (double x : v) m = std::max(m, std::fabs(x));
      return m;
    };
    const double am = max_abs(a.dir), bm = max_abs(b.dir);
    std::printf(
        "   %-8s real   %6zu %9.5f %8.5f %8.4f %7.4f %6.3f | ours %6zu %9.5f %8.5f %8.4f %7.4f %6.3f | %6.3f "
        "%8.3g %6.3f %8.3g%s\n",
        kClsName[c], a.rel_dist.size(), ad.mean, ad.sd, aa.mean, aa.sd, am, b.rel_dist.size(), bd.mean, bd.sd,
        ba.mean, ba.sd, bm, kd.d, kd.p, ka.d, ka.p, c == kLine ? " (dir: not asserted)" : "");
    // Every direction is the true one rounded to whole degrees (rcssserver Rad2IDegRound): at
    // most 0.5 deg off, plus the ground truth's 6 significant digits.
    max_dir_err = std::max({max_dir_err, am, bm});
    // The KS test assumes independent samples. The line direction error is a function of the
    // head angle alone (the rounding of normal - head), and the observer keeps one body angle for
    // tens of cycles on each leg of its route: the 367 line samples of sensors_v18 come from 52
    // distinct head angles (54 in v19_gaussian), which differ between two runs through the turn
    // noise; KS rejects on that
    // dependence, not on a model difference. The line direction is instead held to the exact
    // rounding bound above (in both streams), and its KS figures are printed only.
    const bool dir_tested = c != kLine;
    if (a.rel_dist.size() >= 30 && b.rel_dist.size() >= 30 &&
        (kd.p < kKsAlpha || (dir_tested && ka.p < kKsAlpha))) {
      ks_ok = false;
      ks_msg += std::string(" ") + kClsName[c];
    }
  }
  std::printf("   format: dist on the 0.1 grid / off it:");
  for (int c = 0; c < kNumCls; ++c)
    std::printf(" %s real %d/%d ours %d/%d;", kClsName[c], r.real.dist_on_grid[c], r.real.dist_off_grid[c],
                r.ours.dist_on_grid[c], r.ours.dist_off_grid[c]);
  std::printf(
      "\n   format: dist_chg on the 0.01 grid / off: real %d/%d ours %d/%d; dir_chg off the 0.1 grid: real "
      "%d ours %d\n",
      r.real.chg_on_001, r.real.chg_off_001, r.ours.chg_on_001, r.ours.chg_off_001, r.real.dirchg_off_01,
      r.ours.dirchg_off_01);
  std::printf(
      "   forms seen: arm directions real %d ours %d; t markers real %d ours %d; k markers real %d ours %d; "
      "(F)/(B)/(P) real %d ours %d\n",
      r.real.point_dirs, r.ours.point_dirs, r.real.tackle_marks, r.ours.tackle_marks, r.real.kick_marks,
      r.ours.kick_marks, r.real.close_objects, r.ours.close_objects);
  std::printf("   fullstate arms: %d cycles with a pointing player recorded, %d ours, %d cycles differ\n",
              arm_cycles_real, arm_cycles_ours, arm_cycles_differ);
  std::printf(
      "   sense_body: %d cycles compared, %d disagreements; max |d stamina| %.1f, max |d speed| %.2f\n",
      bodies, body_bad, max_dstamina, max_dspeed);
  for (const auto* ck : {&r.real, &r.ours})
    for (const auto& m : ck->mismatches)
      std::printf("      %s %s\n", ck == &r.real ? "real" : "ours", m.c_str());
  for (const auto& m : cross_bad) std::printf("      cross %s\n", m.c_str());
  for (const auto& m : body_msgs) std::printf("      %s\n", m.c_str());

  EXPECT_TRUE(r.real.mismatches.empty())
      << name << ": the recording contradicts the test's model of rcssserver";
  EXPECT_TRUE(r.ours.mismatches.empty()) << name << ": our see contradicts its own ground truth";
  EXPECT_EQ(cross_compared, cross_equal) << name << ": objects decided alike differ in form";
  EXPECT_GT(cross_compared, 1000) << name;
  EXPECT_TRUE(ks_ok) << name << ": KS rejects at " << kKsAlpha << " for" << ks_msg;
  EXPECT_LE(max_dir_err, 0.55) << name << ": a direction is not the rounded true one";
  // 4. the number format per mode.
  for (int c = 0; c < kNumCls; ++c) {
    const bool unquantised = gaussian && c != kLine;
    for (const auto* ck : {&r.real, &r.ours}) {
      const int on = ck->dist_on_grid[c], off = ck->dist_off_grid[c];
      if (unquantised) {
        EXPECT_GT(off, 5 * on) << name << " " << kClsName[c] << (ck == &r.real ? " real" : " ours");
      } else {
        EXPECT_EQ(off, 0) << name << " " << kClsName[c] << (ck == &r.real ? " real" : " ours");
      }
    }
  }
  for (const auto* ck : {&r.real, &r.ours}) {
    EXPECT_EQ(ck->dirchg_off_01, 0) << name;
    if (gaussian)
      EXPECT_EQ(ck->chg_off_001, 0) << name;  // Quantize(dist_chg, 0.01)
    else
      EXPECT_GT(ck->chg_off_001, 0) << name;  // noisy_dist * Quantize(chg / dist, 0.02)
  }
  EXPECT_EQ(body_bad, 0) << name;
  EXPECT_GT(arm_cycles_real, 0) << name;
  EXPECT_EQ(arm_cycles_differ, 0) << name << ": the arm shows in other cycles than rcssserver's";
  // Stamina and speed differ through the movement noise only (player_rand on the dash): the
  // observer dashes the same number of times in both; 1% of the stamina and 0.1 m/cycle.
  EXPECT_LT(max_dstamina, 80.0) << name;
  EXPECT_LT(max_dspeed, 0.1) << name;
}

TEST(SensorsGolden, V18QuantisationAsTheRealServer) { run("sensors_v18", false); }
TEST(SensorsGolden, V19GaussianAsTheRealServer) { run("sensors_v19_gaussian", true); }
TEST(SensorsGolden, V19QuantisationAsTheRealServer) { run("sensors_v19_quantize", false); }

}  // namespace
}  // namespace unison::server
