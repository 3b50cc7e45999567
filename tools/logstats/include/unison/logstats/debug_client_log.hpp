#pragma once
// The debug-server logs of librcsc players (helios-base and the teams built on it), read as
// decision logs so that `unison-logstats --wm-error` measures their world model by the same metric
// as ours. helios-base writes them with `start.sh --debug-server-logging --log-dir DIR`, one file
// `<team>-<unum>.dcl` per player (the coach's `<team>-coach.dcl` has no self and is not read).
//
// The file alternates "%% step N" lines with one line per decision:
//   %% debug [((debug (format-version 5)) (time T,S) (s SIDE UNUM TYPE X Y VX VY BODY NECK (c "..."))
//             (b X Y [VX VY] (c "gGrRvV")) (t ...) ...)]
// (librcsc rcsc/player/debug_client.cpp, DebugClient::buildString). Read from it:
//  - (time T,S): the beliefs about cycle T (matched to the rcg show of time T); S is librcsc's
//    stopped-time counter, > 0 during a stoppage (the line has no play mode) -> record.stopped;
//  - self, when librcsc trusts its own position: SIDE, UNUM, position [m], velocity [m/cycle], body
//    [deg]; the neck and the comment are not read;
//  - ball, when librcsc has a position: position, velocity only when librcsc trusts it
//    (ball_vel_known = false otherwise), and the comment's counters: g = cycles since the ball position
//    was last updated (also by a heard ball), r = cycles since the player last *saw* the ball
//    (record.ball->age, the "seen in the last 3 cycles" of wm_error), v = cycles since the velocity
//    was last observed (vel_age).
// Frame: librcsc writes in its own team's frame, in which its team always attacks towards +x. For a
// player on the right side this reader negates x, y, vx, vy and turns the body by 180 deg, so the
// records are in the global (rcg) frame like those of read_decision_log.
//
// Bad "%% debug" lines and lines that are neither "%%" lines nor empty are warnings
// "file:line: message"; other "%%" lines (step markers) are skipped.

#include <string>
#include <string_view>

#include "unison/base/expected.hpp"
#include "unison/logstats/decision_log.hpp"

namespace unison::logstats {

/// `<team>-<unum>.dcl` or `.dcl.gz`, not the coach's `<team>-coach.dcl[.gz]` (file name only).
bool is_debug_client_log_name(std::string_view file_name);

/// Parses one "%% debug [...]" line (exposed for tests). The record's side and unum are those of the
/// self block; a line without one (librcsc lost its own position) has side Neutral and unum 0 and no
/// self: read_debug_client_log gives it the log's side and unum. Errors name the part that is wrong.
Expected<DecisionRecord> parse_debug_client_line(std::string_view line);

/// Reads one debug-server log (plain or gzip), source = LibrcscDebugLog, team from the file name.
/// Errors: the file cannot be opened, or has no valid debug line, or none with a self block (then
/// the side is unknown): "x.dcl: no librcsc debug records (3 bad line(s))".
Expected<DecisionLog> read_debug_client_log(const std::string& path);

/// read_debug_client_log for a name is_debug_client_log_name accepts, else read_decision_log.
Expected<DecisionLog> read_any_decision_log(const std::string& path);

}  // namespace unison::logstats
