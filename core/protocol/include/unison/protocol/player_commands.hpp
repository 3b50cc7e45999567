#pragma once
// Player -> server commands (init, dash, turn, kick, say, change_view, ...): see client_messages.hpp,
// which holds the player, online-coach and trainer command types together.
#include "unison/protocol/client_messages.hpp"
