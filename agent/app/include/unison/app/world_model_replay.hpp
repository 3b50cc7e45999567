#pragma once
// Offline replay of a recorded player's world model (unison-player --transcript): the world model
// is run again on exactly the datagrams the player received, with the commands it sent, and
// writes a decision log of the replayed estimates (<out_dir>/<team>-<unum>.jsonl: the world
// fields of agent/decision-log.md; the decision fields are empty). With unchanged settings the
// estimates equal the live player's, so estimator variants can be compared on identical input.
// Transcript lines: "# version V gaussian G comm C goalie K", "< datagram received",
// "> datagram sent".

#include <span>
#include <string>
#include <utility>

#include "unison/base/expected.hpp"
#include "unison/worldmodel/world_model.hpp"

namespace unison {

/// Sets the WorldModelConfig field `name` (the ball filter's, the ones a replay compares) to v;
/// false for an unknown name.
bool set_world_model_field(WorldModelConfig& c, const std::string& name, double v);

/// Replays `path` (<team>-<unum>.msgs[.gz]) with the fields `sets` changed; the number of records
/// written, or an error naming the file (and line).
Expected<int> replay_world_model(const std::string& path, const std::string& out_dir,
                                 std::span<const std::pair<std::string, double>> sets = {});

}  // namespace unison
