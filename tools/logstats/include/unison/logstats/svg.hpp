#pragma once
// A picture of one match as SVG text: the pitch, each team's position heat map (play_on shows),
// the ball's path, and the pass and shot arrows of the event list. Hand-written SVG 1.1, opens in
// any browser. Frame: rcssserver's (y down, as SVG), 1 m = `scale` px, pitch centre in the middle.

#include <iosfwd>
#include <vector>

#include "unison/logstats/events.hpp"
#include "unison/logstats/game.hpp"

namespace unison::logstats {

struct SvgOptions {
  double scale = 8.0;      ///< px per metre
  double heat_cell = 3.0;  ///< [m] heat-map cell size
  bool ball_path = true;
  bool heat_map = true;
  Side side = Side::Neutral;  ///< Neutral: both teams' heat maps and arrows; else only that team's
};

void write_svg(std::ostream& out, const GameLog& game, const std::vector<Event>& events,
               const SvgOptions& o = {});

}  // namespace unison::logstats
