#pragma once
// Test-local reader of the rcssserver-19 golden sensor recordings: for the observer l1, the
// seen flags/lines of every (see ...), the neck and focus point from (sense_body ...), and the
// true pose from (fullstate ...). Deliberately small and independent of core/protocol.

#include <zlib.h>

#include <cstdlib>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "unison/model/pitch.hpp"
#include "unison/worldmodel/localization.hpp"

namespace unison::testing {

struct SeeFrame {
  Cycle time = 0;
  std::vector<FlagObservation> flags;
  std::vector<LineObservation> lines;
  double neck_deg = 0;          ///< sense_body (head_angle A) of the same cycle
  std::optional<double> focus_dist;
  double focus_dir = 0;
  Vec2 true_pos;                ///< fullstate of the same cycle
  double true_body_deg = 0;
  double true_neck_deg = 0;
};

inline std::vector<std::string> read_gz_lines(const std::string& path) {
  std::vector<std::string> out;
  gzFile f = gzopen(path.c_str(), "rb");
  if (!f) return out;
  std::string cur;
  char buf[1 << 16];
  int n = 0;
  while ((n = gzread(f, buf, sizeof buf)) > 0) {
    for (int i = 0; i < n; ++i) {
      if (buf[i] == '\n') {
        out.push_back(std::move(cur));
        cur.clear();
      } else {
        cur.push_back(buf[i]);
      }
    }
  }
  if (!cur.empty()) out.push_back(std::move(cur));
  gzclose(f);
  return out;
}

/// Numbers separated by spaces in s (stops at the first non-number token).
inline std::vector<double> numbers(std::string_view s) {
  std::vector<double> v;
  std::string tmp(s);
  const char* p = tmp.c_str();
  while (*p) {
    while (*p == ' ') ++p;
    if (!*p) break;
    char* end = nullptr;
    const double d = std::strtod(p, &end);
    if (end == p) break;
    v.push_back(d);
    p = end;
  }
  return v;
}

/// Value list after "(key " up to the closing parenthesis, e.g. "(head_angle 45)" -> {45}.
inline std::vector<double> field(std::string_view msg, std::string_view key) {
  const std::string k = "(" + std::string(key) + " ";
  const auto p = msg.find(k);
  if (p == std::string_view::npos) return {};
  const auto e = msg.find(')', p);
  return numbers(msg.substr(p + k.size(), e - p - k.size()));
}

/// All frames of the observer l1 where a see and a fullstate of the same cycle exist.
inline std::vector<SeeFrame> read_frames(const std::string& path) {
  std::vector<SeeFrame> frames;
  double neck = 0;
  std::optional<double> focus_dist;
  double focus_dir = 0;
  std::optional<Cycle> truth_time;
  Vec2 truth_pos;
  double truth_body = 0, truth_neck = 0;
  for (const std::string& line : read_gz_lines(path)) {
    if (line.rfind("S> l1 (", 0) != 0) continue;
    const std::string_view msg = std::string_view(line).substr(6);
    if (msg.rfind("(sense_body ", 0) == 0) {
      const auto h = field(msg, "head_angle");
      if (!h.empty()) neck = h[0];
      const auto f = field(msg, "focus_point");
      if (f.size() == 2) focus_dist = f[0], focus_dir = f[1];
    } else if (msg.rfind("(fullstate ", 0) == 0) {
      const auto t = numbers(msg.substr(11));
      const auto p = msg.find("((p l 1 ");
      if (t.empty() || p == std::string_view::npos) continue;
      const auto close = msg.find(')', p);
      const auto v = numbers(msg.substr(close + 1));
      if (v.size() < 6) continue;
      truth_time = static_cast<Cycle>(t[0]);
      truth_pos = {v[0], v[1]};
      truth_body = v[4];
      truth_neck = v[5];
    } else if (msg.rfind("(see ", 0) == 0) {
      const auto t = numbers(msg.substr(5));
      if (t.empty() || !truth_time || *truth_time != static_cast<Cycle>(t[0])) continue;
      SeeFrame fr;
      fr.time = static_cast<Cycle>(t[0]);
      fr.neck_deg = neck;
      fr.focus_dist = focus_dist;
      fr.focus_dir = focus_dir;
      fr.true_pos = truth_pos;
      fr.true_body_deg = truth_body;
      fr.true_neck_deg = truth_neck;
      std::size_t p = 0;
      while ((p = msg.find("((", p)) != std::string_view::npos) {
        const auto name_end = msg.find(')', p);
        const std::string_view name = msg.substr(p + 2, name_end - p - 2);
        const auto obj_end = msg.find(')', name_end + 1);
        const auto v = numbers(msg.substr(name_end + 1, obj_end - name_end - 1));
        p = obj_end;
        const auto id = find_landmark(name);
        if (!id || v.empty()) continue;
        const Landmark& lm = landmark(*id);
        if (lm.kind == LandmarkKind::Line) {
          const auto l = v.size() >= 2 ? line_observation(lm, v[0], v[1]) : line_observation(lm, std::nullopt, v[0]);
          if (l) fr.lines.push_back(*l);
        } else if (v.size() >= 2) {
          fr.flags.push_back(*flag_observation(lm, v[0], v[1]));
        }
      }
      frames.push_back(std::move(fr));
    }
  }
  return frames;
}

}  // namespace unison::testing
