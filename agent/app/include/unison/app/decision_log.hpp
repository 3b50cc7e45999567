#pragma once
// The per-player decision log: one JSON object per decided cycle (JSON Lines), in
// <dir>/<team>-<unum>.jsonl. Fields (global frame, m, m/cycle, deg):
//   {"t":T,"mode":"play_on","side":"l","unum":7,
//    "self":{"x","y","vx","vy","body","neck","stamina","effort","sigma","fix":T},
//    "ball":{"x","y","vx","vy","age","vel_age","sigma"} | null,
//    "players":[{"side":"l"|"r"|"?","unum":N|null,"goalie":bool,"x","y","age"}...],
//    "action":"intercept","target":[x,y]|null,"receiver":N|null,"reach":{"me","mate","opp"},
//    "commands":"(dash 100)(turn_neck 12)(done)"}
// The coordination issue adds its team assignment to the same record.

#include <cstdio>
#include <memory>
#include <string>
#include <string_view>

#include "unison/base/expected.hpp"
#include "unison/decision/brain.hpp"
#include "unison/worldmodel/world_model.hpp"

namespace unison {

class DecisionLog {
 public:
  /// Creates the folder if needed and opens <dir>/<team>-<unum>.jsonl for writing.
  static Expected<DecisionLog> open(const std::string& dir, const std::string& team, Unum unum);
  DecisionLog(DecisionLog&&) noexcept;
  DecisionLog& operator=(DecisionLog&&) noexcept;
  ~DecisionLog();

  void write(const WorldModel& wm, const Decision& d, std::string_view commands);
  void flush();
  [[nodiscard]] const std::string& path() const { return path_; }
  [[nodiscard]] long records() const { return records_; }

  /// The record as one JSON line (without '\n'), also used by tests.
  static std::string record(const WorldModel& wm, const Decision& d, std::string_view commands);
  /// Appends the record (without '\n') to `out`.
  static void append_record(std::string& out, const WorldModel& wm, const Decision& d,
                            std::string_view commands);

 private:
  DecisionLog(std::FILE* f, std::string path) : file_(f), path_(std::move(path)) {}
  std::FILE* file_ = nullptr;
  std::string path_;
  std::string pending_;  ///< complete lines not yet written
  static constexpr std::size_t kFlushBytes = 64 * 1024;
  long records_ = 0;
};

}  // namespace unison
