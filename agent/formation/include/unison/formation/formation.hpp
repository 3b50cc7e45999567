#pragma once
// Formations: home positions of the 11 roles as a pure function of the ball position, one
// Formation per situation (before kick-off, normal play, defense, offense, set plays).
// File format: formations/README.md. Frame: the team's own frame, x towards the opponent goal
// [m], y as rcssserver's y for the left team (y down = right-hand side when attacking +x).
// A right-side player turns own-frame positions into global ones by multiplying by side_sign.

#include <array>
#include <filesystem>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "unison/base/expected.hpp"
#include "unison/base/ids.hpp"
#include "unison/formation/delaunay.hpp"
#include "unison/geom/vec2.hpp"

namespace unison {

enum class RoleType { Goalie, Defender, Midfielder, Forward };

/// "G", "DF", "MF", "FW" (helios-base's RoleType tokens).
std::string_view role_type_token(RoleType t);

struct Role {
  Unum unum = 0;     ///< 1..11
  std::string name;  ///< e.g. "CenterBackL"
  RoleType type = RoleType::Midfielder;
  Unum mirror = 0;  ///< partner under y-mirroring (itself for central roles); 0 without symmetry
};

/// One training sample: ball position -> the 11 home positions (index unum-1), own frame [m].
struct FormationSample {
  Vec2 ball;
  std::array<Vec2, kMaxPlayers> homes{};
  int line = 0;           ///< line of the file it comes from
  bool mirrored = false;  ///< generated from the sample on `line` by the y-mirror symmetry
};

class Formation {
 public:
  [[nodiscard]] const std::string& name() const { return name_; }
  [[nodiscard]] bool symmetric() const { return symmetric_; }
  [[nodiscard]] const std::array<Role, kMaxPlayers>& roles() const { return roles_; }
  /// All samples, explicit ones first in file order, then the mirrored ones.
  [[nodiscard]] std::span<const FormationSample> samples() const { return samples_; }
  [[nodiscard]] const DelaunayTriangulation& triangulation() const { return triangulation_; }

  /// Home positions for the ball at `ball` (own frame): barycentric interpolation of the
  /// samples of the Delaunay triangle holding the ball; outside the samples' convex hull the
  /// ball is projected onto the nearest hull edge. Exact at sample points, continuous.
  [[nodiscard]] std::array<Vec2, kMaxPlayers> home_positions(const Vec2& ball) const;
  /// Home position of one role (unum 1..11).
  [[nodiscard]] Vec2 home_position(Unum unum, const Vec2& ball) const;

 private:
  friend Expected<Formation> parse_formation(std::string_view, std::string_view);
  Formation(std::string name, bool symmetric, std::array<Role, kMaxPlayers> roles,
            std::vector<FormationSample> samples, DelaunayTriangulation tri)
      : name_(std::move(name)),
        symmetric_(symmetric),
        roles_(std::move(roles)),
        samples_(std::move(samples)),
        triangulation_(std::move(tri)) {}

  std::string name_;
  bool symmetric_ = false;
  std::array<Role, kMaxPlayers> roles_{};
  std::vector<FormationSample> samples_;
  DelaunayTriangulation triangulation_;
};

/// Parses a formation file's text; `source` (usually the path) prefixes every error as
/// "source:line: problem".
Expected<Formation> parse_formation(std::string_view text, std::string_view source);
/// Reads and parses a file; errors are "path:line: problem" (or "path: cannot open").
Expected<Formation> load_formation(const std::filesystem::path& file);

/// The situations a team has a formation for; each is one file in the formations folder.
enum class Situation { BeforeKickOff, Normal, Defense, Offense, SetplayOur, SetplayOpp };
inline constexpr std::array<Situation, 6> kAllSituations{Situation::BeforeKickOff, Situation::Normal,
                                                         Situation::Defense,       Situation::Offense,
                                                         Situation::SetplayOur,    Situation::SetplayOpp};
/// "before-kick-off.conf", "normal.conf", "defense.conf", "offense.conf", "setplay-our.conf",
/// "setplay-opp.conf".
std::string_view formation_file_name(Situation s);

/// The six formations of a team.
class FormationSet {
 public:
  [[nodiscard]] const Formation& get(Situation s) const {
    return formations_.at(static_cast<std::size_t>(s));
  }

 private:
  friend Expected<FormationSet> load_formation_set(const std::filesystem::path&);
  explicit FormationSet(std::vector<Formation> f) : formations_(std::move(f)) {}
  std::vector<Formation> formations_;  // indexed by Situation
};

/// Loads every formation_file_name() from `dir`; the first failing file's error is returned.
Expected<FormationSet> load_formation_set(const std::filesystem::path& dir);

}  // namespace unison
