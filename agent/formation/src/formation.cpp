#include "unison/formation/formation.hpp"

#include <fmt/format.h>
#include <charconv>
#include <cmath>
#include <fstream>
#include <optional>
#include <sstream>

namespace unison {
namespace {

// rcssserver's fixed pitch size (PITCH_LENGTH 105, PITCH_WIDTH 68): home positions and sample
// ball positions must lie on the pitch.
constexpr double kHalfLength = 52.5;   // [m]
constexpr double kHalfWidth = 34.0;    // [m]
constexpr double kSameBall = 1e-6;     // [m] two sample balls closer than this are duplicates
constexpr double kSymmetryTol = 0.01;  // [m] tolerance of the y = 0 sample symmetry check

constexpr int kFormatVersion = 1;

std::vector<std::string_view> split_tokens(std::string_view line) {
  std::vector<std::string_view> out;
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && (line[i] == ' ' || line[i] == '\t' || line[i] == '\r')) ++i;
    const std::size_t b = i;
    while (i < line.size() && line[i] != ' ' && line[i] != '\t' && line[i] != '\r') ++i;
    if (i > b) out.push_back(line.substr(b, i - b));
  }
  return out;
}

std::optional<double> to_double(std::string_view s) {
  double v = 0.0;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec != std::errc{} || end != s.data() + s.size() || !std::isfinite(v)) return std::nullopt;
  return v;
}

std::optional<int> to_int(std::string_view s) {
  int v = 0;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec != std::errc{} || end != s.data() + s.size()) return std::nullopt;
  return v;
}

std::optional<RoleType> to_role_type(std::string_view s) {
  if (s == "G") return RoleType::Goalie;
  if (s == "DF") return RoleType::Defender;
  if (s == "MF") return RoleType::Midfielder;
  if (s == "FW") return RoleType::Forward;
  return std::nullopt;
}

bool on_pitch(const Vec2& p) { return std::fabs(p.x) <= kHalfLength && std::fabs(p.y) <= kHalfWidth; }

}  // namespace

std::string_view role_type_token(RoleType t) {
  switch (t) {
    case RoleType::Goalie: return "G";
    case RoleType::Defender: return "DF";
    case RoleType::Midfielder: return "MF";
    case RoleType::Forward: return "FW";
  }
  return "?";
}

Expected<Formation> parse_formation(std::string_view text, std::string_view source) {
  const auto fail = [&](int line, std::string msg) {
    return unexpected(std::move(msg), fmt::format("{}:{}", source, line));
  };

  bool have_header = false;
  std::string name;
  std::optional<bool> symmetric;
  std::array<Role, kMaxPlayers> roles{};
  std::array<int, kMaxPlayers> role_line{};  // 0 = not yet defined
  std::vector<FormationSample> samples;
  int line_no = 0;

  std::size_t pos = 0;
  while (pos <= text.size()) {
    if (pos == text.size() && line_no > 0) break;  // the "line" after a final newline
    const std::size_t eol = std::min(text.find('\n', pos), text.size());
    std::string_view line = text.substr(pos, eol - pos);
    pos = eol + 1;
    ++line_no;
    if (const std::size_t hash = line.find('#'); hash != std::string_view::npos) line = line.substr(0, hash);
    const auto tok = split_tokens(line);
    if (tok.empty()) {
      if (eol == text.size()) break;
      continue;
    }
    const std::string_view kw = tok[0];

    if (!have_header) {
      if (kw != "unison-formation")
        return fail(line_no, fmt::format("expected 'unison-formation {}' as the first statement, got '{}'",
                                         kFormatVersion, kw));
      if (tok.size() != 2)
        return fail(line_no, "'unison-formation' takes exactly one argument (the format version)");
      const auto v = to_int(tok[1]);
      if (!v) return fail(line_no, fmt::format("bad format version '{}'", tok[1]));
      if (*v != kFormatVersion)
        return fail(line_no,
                    fmt::format("unsupported format version {} (this reader knows {})", *v, kFormatVersion));
      have_header = true;
    } else if (kw == "name") {
      if (tok.size() != 2) return fail(line_no, "'name' takes exactly one word");
      name = std::string(tok[1]);
    } else if (kw == "method") {
      if (tok.size() != 2 || tok[1] != "delaunay")
        return fail(line_no, fmt::format("unknown method '{}' (only 'delaunay' is supported)",
                                         tok.size() > 1 ? tok[1] : ""));
    } else if (kw == "symmetry") {
      if (symmetric) return fail(line_no, "'symmetry' given twice");
      if (tok.size() != 2 || (tok[1] != "mirror-y" && tok[1] != "none"))
        return fail(line_no, fmt::format("symmetry must be 'mirror-y' or 'none', got '{}'",
                                         tok.size() > 1 ? tok[1] : ""));
      symmetric = tok[1] == "mirror-y";
    } else if (kw == "role") {
      if (!symmetric) return fail(line_no, "'symmetry' must come before the first 'role'");
      if (!samples.empty()) return fail(line_no, "all 'role' lines must come before the first 'sample'");
      if (tok.size() != 5)
        return fail(line_no,
                    fmt::format("'role' needs 4 fields (unum name type mirror), got {}", tok.size() - 1));
      const auto unum = to_int(tok[1]);
      if (!unum || *unum < 1 || *unum > kMaxPlayers)
        return fail(line_no, fmt::format("unknown role number '{}' (must be 1..11)", tok[1]));
      if (role_line[*unum - 1] != 0)
        return fail(line_no, fmt::format("role {} already defined on line {}", *unum, role_line[*unum - 1]));
      const auto type = to_role_type(tok[3]);
      if (!type) return fail(line_no, fmt::format("unknown role type '{}' (G, DF, MF or FW)", tok[3]));
      Unum mirror = 0;
      if (*symmetric) {
        const auto m = to_int(tok[4]);
        if (!m || *m < 1 || *m > kMaxPlayers)
          return fail(line_no, fmt::format("unknown mirror role '{}' (must be 1..11)", tok[4]));
        mirror = *m;
      } else if (tok[4] != "-") {
        return fail(line_no, fmt::format("mirror must be '-' with 'symmetry none', got '{}'", tok[4]));
      }
      roles[*unum - 1] = Role{*unum, std::string(tok[2]), *type, mirror};
      role_line[*unum - 1] = line_no;
    } else if (kw == "sample") {
      for (int i = 0; i < kMaxPlayers; ++i)
        if (role_line[i] == 0) return fail(line_no, fmt::format("sample before role {} is defined", i + 1));
      constexpr std::size_t kFields = 1 + 2 + 1 + 2 * kMaxPlayers;  // sample bx by -> 22 numbers
      if (tok.size() != kFields || tok[3] != "->")
        return fail(
            line_no,
            fmt::format(
                "'sample' needs 'BX BY ->' and 22 numbers (x y of roles 1..11): expected {} fields, got {}",
                kFields - 1, tok.size() - 1));
      FormationSample s;
      s.line = line_no;
      std::array<double, 2 + 2 * kMaxPlayers> v{};
      for (std::size_t i = 0, t = 1; i < v.size(); ++i, ++t) {
        if (t == 3) ++t;  // skip "->"
        const auto d = to_double(tok[t]);
        if (!d) return fail(line_no, fmt::format("bad number '{}' in field {}", tok[t], t));
        v[i] = *d;
      }
      s.ball = {v[0], v[1]};
      if (!on_pitch(s.ball))
        return fail(line_no,
                    fmt::format("ball ({}, {}) is off the pitch (|x| <= 52.5, |y| <= 34)", v[0], v[1]));
      for (int r = 0; r < kMaxPlayers; ++r) {
        s.homes[r] = {v[2 + 2 * r], v[3 + 2 * r]};
        if (!on_pitch(s.homes[r]))
          return fail(line_no,
                      fmt::format("home of role {} ({}, {}) is off the pitch (|x| <= 52.5, |y| <= 34)", r + 1,
                                  s.homes[r].x, s.homes[r].y));
      }
      for (const FormationSample& o : samples)
        if (o.ball.dist(s.ball) < kSameBall)
          return fail(line_no, fmt::format("duplicate sample: ball ({}, {}) already given on line {}", v[0],
                                           v[1], o.line));
      samples.push_back(s);
    } else {
      return fail(line_no, fmt::format("unknown statement '{}'", kw));
    }
    if (eol == text.size()) break;
  }

  if (!have_header)
    return fail(line_no, fmt::format("empty file: expected 'unison-formation {}'", kFormatVersion));
  if (!symmetric) return fail(line_no, "missing 'symmetry' statement");
  for (int i = 0; i < kMaxPlayers; ++i)
    if (role_line[i] == 0) return fail(line_no, fmt::format("role {} is not defined", i + 1));

  if (*symmetric) {
    for (const Role& r : roles) {
      const Role& partner = roles[r.mirror - 1];
      if (partner.mirror != r.unum)
        return fail(role_line[r.unum - 1], fmt::format("role {} mirrors role {}, but role {} mirrors role {}",
                                                       r.unum, r.mirror, partner.unum, partner.mirror));
    }
    const std::size_t explicit_count = samples.size();
    for (std::size_t k = 0; k < explicit_count; ++k) {
      const FormationSample& s = samples[k];
      if (std::fabs(s.ball.y) < kSameBall) {
        // On the axis the sample is its own mirror: it must be symmetric itself.
        for (const Role& r : roles) {
          const Vec2 a = s.homes[r.unum - 1];
          const Vec2 b = s.homes[r.mirror - 1];
          if (std::fabs(a.x - b.x) > kSymmetryTol || std::fabs(a.y + b.y) > kSymmetryTol)
            return fail(s.line, fmt::format("ball on the axis (y = 0) but the sample is not "
                                            "mirror-symmetric: role {} ({}, {}) vs role {} ({}, {})",
                                            r.unum, a.x, a.y, r.mirror, b.x, b.y));
        }
        continue;
      }
      FormationSample m;
      m.ball = {s.ball.x, -s.ball.y};
      m.line = s.line;
      m.mirrored = true;
      for (const Role& r : roles) m.homes[r.unum - 1] = {s.homes[r.mirror - 1].x, -s.homes[r.mirror - 1].y};
      for (std::size_t o = 0; o < explicit_count; ++o)
        if (samples[o].ball.dist(m.ball) < kSameBall)
          return fail(samples[o].line,
                      fmt::format("duplicate sample: ball ({}, {}) is the mirror of the sample on line {} "
                                  "('symmetry mirror-y' generates it)",
                                  m.ball.x, m.ball.y, s.line));
      samples.push_back(m);
    }
  }

  if (samples.size() < 3)
    return fail(line_no,
                fmt::format("fewer than 3 samples ({} after mirroring): cannot triangulate", samples.size()));
  std::vector<Vec2> balls;
  balls.reserve(samples.size());
  for (const FormationSample& s : samples) balls.push_back(s.ball);
  auto tri = DelaunayTriangulation::build(balls);
  if (!tri) return fail(line_no, "sample ball positions: " + tri.error().message);
  return Formation(std::move(name), *symmetric, std::move(roles), std::move(samples), std::move(*tri));
}

Expected<Formation> load_formation(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) return unexpected("cannot open file", file.string());
  std::ostringstream ss;
  ss << in.rdbuf();
  return parse_formation(ss.str(), file.string());
}

std::array<Vec2, kMaxPlayers> Formation::home_positions(const Vec2& ball) const {
  const Barycentric b = triangulation_.locate(ball);
  std::array<Vec2, kMaxPlayers> out{};
  for (int k = 0; k < 3; ++k) {
    if (b.w[k] == 0.0) continue;
    const FormationSample& s = samples_[b.v[k]];
    for (int r = 0; r < kMaxPlayers; ++r) out[r] += s.homes[r] * b.w[k];
  }
  return out;
}

Vec2 Formation::home_position(Unum unum, const Vec2& ball) const {
  const Barycentric b = triangulation_.locate(ball);
  Vec2 out{};
  for (int k = 0; k < 3; ++k)
    if (b.w[k] != 0.0) out += samples_[b.v[k]].homes[unum - 1] * b.w[k];
  return out;
}

std::string_view formation_file_name(Situation s) {
  switch (s) {
    case Situation::BeforeKickOff: return "before-kick-off.conf";
    case Situation::Normal: return "normal.conf";
    case Situation::Defense: return "defense.conf";
    case Situation::Offense: return "offense.conf";
    case Situation::SetplayOur: return "setplay-our.conf";
    case Situation::SetplayOpp: return "setplay-opp.conf";
  }
  return "";
}

Expected<FormationSet> load_formation_set(const std::filesystem::path& dir) {
  std::vector<Formation> all;
  for (Situation s : kAllSituations) {
    auto f = load_formation(dir / formation_file_name(s));
    if (!f) return unexpected(f.error());
    all.push_back(std::move(*f));
  }
  return FormationSet(std::move(all));
}

}  // namespace unison
