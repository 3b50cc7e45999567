#pragma once
// The commands the trainer and the online coach share, read and answered as rcssserver's
// coach.cpp does for both. Private to server-mini.

#include <optional>
#include <string>
#include <string_view>

#include "unison/server/match.hpp"

namespace unison::server {

/// (team_names): "(ok team_names (team l A) (team r B))" with rcssserver's std::endl.
std::string team_names_reply(const Match& m);
/// (check_ball): "(ok check_ball T WHERE)" (rcssserver's ballPosInfo boxes).
std::string check_ball_reply(const ServerParams& sp, const Match& m);
/// " ( WORD %15[^ ()]": true for on, false for off, nullopt otherwise (illegal_command_form).
std::optional<bool> read_on_off(std::string_view text, std::string_view word);
/// " ( compression %d": the level, nullopt when missing or above the gzip levels (illegal).
std::optional<long> read_compression(std::string_view text);
/// The answer to a legal (compression N): level <= 0 is what we do anyway, no compression.
std::string compression_reply(long level);
/// " ( %s %[-0-9a-zA-Z ().+*/?<>_]": an unquoted coach say after its head word; nullopt when
/// nothing of the set follows.
std::optional<std::string_view> read_unquoted_say(std::string_view text);
/// A coach say as heard: cut to say_coach_msg_size, or its trailing ')' chopped when it fits.
std::string fit_coach_say(std::string_view said, int say_coach_msg_size);

}  // namespace unison::server
