#pragma once
// Test-local frames of the rcssserver-19 golden sensor recordings for the observer l1: the
// landmarks of every (see ...) as localization observations (landmark_observations(), as the
// world model reads them), the neck and focus point from the (sense_body ...) and the true pose
// from the (fullstate ...) of the same cycle. The recording is read by tests/support and every
// message typed by core/protocol.

#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "unison/protocol/server_messages.hpp"
#include "unison/test_support/fixture_trace.hpp"
#include "unison/worldmodel/localization.hpp"

namespace unison::testing {

struct SeeFrame {
  Cycle time = 0;
  std::vector<FlagObservation> flags;
  std::vector<LineObservation> lines;
  double neck_deg = 0;  ///< sense_body (head_angle A) of the same cycle
  std::optional<double> focus_dist;
  double focus_dir = 0;
  Vec2 true_pos;  ///< fullstate of the same cycle
  double true_body_deg = 0;
  double true_neck_deg = 0;
};

/// All frames of the observer l1 where a see and a fullstate of the same cycle exist; empty when
/// the file cannot be read.
inline std::vector<SeeFrame> read_frames(const std::string& path) {
  std::vector<SeeFrame> frames;
  const auto lines = test_support::read_fixture_trace(path);
  if (!lines) return frames;
  double neck = 0;
  std::optional<double> focus_dist;
  double focus_dir = 0;
  std::optional<protocol::Fullstate> truth;
  for (const test_support::TraceLine& t : *lines) {
    if (t.kind != test_support::TraceLine::Kind::FromServer || t.client != "l1") continue;
    auto msg = protocol::parse_server_message(t.text);
    if (!msg) continue;
    if (const auto* sb = std::get_if<protocol::SenseBody>(&*msg)) {
      neck = sb->head_angle;
      if (sb->focus_point_dist)
        focus_dist = *sb->focus_point_dist, focus_dir = sb->focus_point_dir.value_or(0.0);
    } else if (auto* fs = std::get_if<protocol::Fullstate>(&*msg)) {
      truth = std::move(*fs);
    } else if (const auto* see = std::get_if<protocol::See>(&*msg)) {
      if (!truth || truth->time != see->time) continue;
      const protocol::FullstatePlayer* me = nullptr;
      for (const auto& p : truth->players)
        if (p.side == Side::Left && p.unum == 1) me = &p;
      if (!me) continue;
      SeeFrame fr;
      fr.time = see->time;
      fr.neck_deg = neck;
      fr.focus_dist = focus_dist;
      fr.focus_dir = focus_dir;
      fr.true_pos = {me->x, me->y};
      fr.true_body_deg = me->body;
      fr.true_neck_deg = me->neck;
      auto obs = landmark_observations(*see);
      fr.flags = std::move(obs.flags);
      fr.lines = std::move(obs.lines);
      frames.push_back(std::move(fr));
    }
  }
  return frames;
}

}  // namespace unison::testing
