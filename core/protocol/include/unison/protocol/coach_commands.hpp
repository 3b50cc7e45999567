#pragma once
// Online-coach and trainer commands (change_player_type, say, eye, ear, look, move, change_mode,
// start, recover, team_names, ...): see client_messages.hpp.
#include "unison/protocol/client_messages.hpp"
