#include "unison/model/pitch.hpp"

#include <algorithm>

namespace unison {
namespace {

constexpr double kL = Pitch::kHalfLength;                    // 52.5
constexpr double kW = Pitch::kHalfWidth;                     // 34
constexpr double kOL = Pitch::kHalfLength + Pitch::kMargin;  // 57.5: outer flags beyond the goal lines
constexpr double kOW = Pitch::kHalfWidth + Pitch::kMargin;   // 39: outer flags beyond the touch lines
// rcssserver's GOAL_MOUTH_L/R (landmarkreader.cpp): the post flags at y = -+7.01, a constant.
constexpr double kPostFlagY = 7.01;
constexpr double kPenX = Pitch::kHalfLength - Pitch::kPenaltyAreaLength;  // 36
constexpr double kPenY = Pitch::kPenaltyAreaHalfWidth;                    // 20.16

using K = LandmarkKind;

// In rcssserver's order (LandmarkReader::loadDefaults, then Field's lines l, r, t, b).
constexpr std::array<Landmark, kNumLandmarks> kLandmarks{{
    {"f c", K::Flag, {0.0, 0.0}},
    {"f c t", K::Flag, {0.0, -kW}},
    {"f c b", K::Flag, {0.0, kW}},
    {"f r t", K::Flag, {kL, -kW}},
    {"f r b", K::Flag, {kL, kW}},
    {"f l t", K::Flag, {-kL, -kW}},
    {"f l b", K::Flag, {-kL, kW}},
    {"f g r b", K::Flag, {kL, kPostFlagY}},
    {"g r", K::Goal, {kL, 0.0}},
    {"f g r t", K::Flag, {kL, -kPostFlagY}},
    {"f g l b", K::Flag, {-kL, kPostFlagY}},
    {"g l", K::Goal, {-kL, 0.0}},
    {"f g l t", K::Flag, {-kL, -kPostFlagY}},
    {"f p r b", K::Flag, {kPenX, kPenY}},
    {"f p r c", K::Flag, {kPenX, 0.0}},
    {"f p r t", K::Flag, {kPenX, -kPenY}},
    {"f p l b", K::Flag, {-kPenX, kPenY}},
    {"f p l c", K::Flag, {-kPenX, 0.0}},
    {"f p l t", K::Flag, {-kPenX, -kPenY}},
    {"f t 0", K::Flag, {0.0, -kOW}},
    {"f t r 10", K::Flag, {10.0, -kOW}},
    {"f t r 20", K::Flag, {20.0, -kOW}},
    {"f t r 30", K::Flag, {30.0, -kOW}},
    {"f t r 40", K::Flag, {40.0, -kOW}},
    {"f t r 50", K::Flag, {50.0, -kOW}},
    {"f t l 10", K::Flag, {-10.0, -kOW}},
    {"f t l 20", K::Flag, {-20.0, -kOW}},
    {"f t l 30", K::Flag, {-30.0, -kOW}},
    {"f t l 40", K::Flag, {-40.0, -kOW}},
    {"f t l 50", K::Flag, {-50.0, -kOW}},
    {"f b 0", K::Flag, {0.0, kOW}},
    {"f b r 10", K::Flag, {10.0, kOW}},
    {"f b r 20", K::Flag, {20.0, kOW}},
    {"f b r 30", K::Flag, {30.0, kOW}},
    {"f b r 40", K::Flag, {40.0, kOW}},
    {"f b r 50", K::Flag, {50.0, kOW}},
    {"f b l 10", K::Flag, {-10.0, kOW}},
    {"f b l 20", K::Flag, {-20.0, kOW}},
    {"f b l 30", K::Flag, {-30.0, kOW}},
    {"f b l 40", K::Flag, {-40.0, kOW}},
    {"f b l 50", K::Flag, {-50.0, kOW}},
    {"f r 0", K::Flag, {kOL, 0.0}},
    {"f r t 10", K::Flag, {kOL, -10.0}},
    {"f r t 20", K::Flag, {kOL, -20.0}},
    {"f r t 30", K::Flag, {kOL, -30.0}},
    {"f r b 10", K::Flag, {kOL, 10.0}},
    {"f r b 20", K::Flag, {kOL, 20.0}},
    {"f r b 30", K::Flag, {kOL, 30.0}},
    {"f l 0", K::Flag, {-kOL, 0.0}},
    {"f l t 10", K::Flag, {-kOL, -10.0}},
    {"f l t 20", K::Flag, {-kOL, -20.0}},
    {"f l t 30", K::Flag, {-kOL, -30.0}},
    {"f l b 10", K::Flag, {-kOL, 10.0}},
    {"f l b 20", K::Flag, {-kOL, 20.0}},
    {"f l b 30", K::Flag, {-kOL, 30.0}},
    {"l l", K::Line, {-kL, 0.0}},
    {"l r", K::Line, {kL, 0.0}},
    {"l t", K::Line, {0.0, -kW}},
    {"l b", K::Line, {0.0, kW}},
}};

// The ids ordered by name, for a binary search (built at compile time).
constexpr std::array<LandmarkId, kNumLandmarks> make_sorted_ids() {
  std::array<LandmarkId, kNumLandmarks> ids{};
  for (int i = 0; i < kNumLandmarks; ++i) ids[i] = static_cast<LandmarkId>(i);
  for (int i = 1; i < kNumLandmarks; ++i) {  // insertion sort: constexpr and tiny
    for (int j = i; j > 0 && kLandmarks[ids[j]].name < kLandmarks[ids[j - 1]].name; --j) {
      std::swap(ids[j], ids[j - 1]);
    }
  }
  return ids;
}
constexpr std::array<LandmarkId, kNumLandmarks> kSortedIds = make_sorted_ids();

constexpr bool names_unique() {
  for (int i = 1; i < kNumLandmarks; ++i) {
    if (kLandmarks[kSortedIds[i]].name == kLandmarks[kSortedIds[i - 1]].name) return false;
  }
  return true;
}
static_assert(names_unique(), "landmark names must be unique");
static_assert(kLandmarks[kNumFlags].kind == K::Line && kLandmarks[kNumFlags - 1].kind != K::Line);

}  // namespace

std::span<const Landmark, kNumLandmarks> landmarks() {
  return std::span<const Landmark, kNumLandmarks>{kLandmarks};
}
std::span<const Landmark, kNumFlags> flags() { return landmarks().first<kNumFlags>(); }
std::span<const Landmark, kNumLines> lines() { return landmarks().last<kNumLines>(); }

std::optional<LandmarkId> find_landmark(std::string_view name) {
  if (name.size() >= 2 && name.front() == '(' && name.back() == ')') name = name.substr(1, name.size() - 2);
  const auto it = std::lower_bound(kSortedIds.begin(), kSortedIds.end(), name,
                                   [](LandmarkId id, std::string_view n) { return kLandmarks[id].name < n; });
  if (it == kSortedIds.end() || kLandmarks[*it].name != name) return std::nullopt;
  return *it;
}

Segment line_segment(const Landmark& line) {
  if (line.pos.y == 0.0) return {{line.pos.x, -kW}, {line.pos.x, kW}};  // goal line l l / l r
  return {{-kL, line.pos.y}, {kL, line.pos.y}};                         // touch line l t / l b
}

Rect Pitch::penalty_area(Side side) {
  if (side == Side::Right)
    return {{kHalfLength - kPenaltyAreaLength, -kPenaltyAreaHalfWidth}, {kHalfLength, kPenaltyAreaHalfWidth}};
  return {{-kHalfLength, -kPenaltyAreaHalfWidth}, {-kHalfLength + kPenaltyAreaLength, kPenaltyAreaHalfWidth}};
}

Rect Pitch::goal_area(Side side) {
  if (side == Side::Right)
    return {{kHalfLength - kGoalAreaLength, -kGoalAreaHalfWidth}, {kHalfLength, kGoalAreaHalfWidth}};
  return {{-kHalfLength, -kGoalAreaHalfWidth}, {-kHalfLength + kGoalAreaLength, kGoalAreaHalfWidth}};
}

Segment Pitch::goal_mouth(Side side, const ServerParams& sp) {
  const double x = goal_center(side).x;
  return {{x, -sp.goal_width / 2.0}, {x, sp.goal_width / 2.0}};
}

Vec2 clamp_to_field(Vec2 p, double margin) {
  p.x = std::clamp(p.x, -Pitch::kHalfLength + margin, Pitch::kHalfLength - margin);
  p.y = std::clamp(p.y, -Pitch::kHalfWidth + margin, Pitch::kHalfWidth - margin);
  return p;
}

std::array<Circle, 4> Pitch::goal_posts(const ServerParams& sp) {
  const double x = kHalfLength - kGoalPostRadius;
  const double y = sp.goal_width / 2.0 + kGoalPostRadius;
  return {{{{-x, -y}, kGoalPostRadius},
           {{-x, y}, kGoalPostRadius},
           {{x, -y}, kGoalPostRadius},
           {{x, y}, kGoalPostRadius}}};
}

}  // namespace unison
