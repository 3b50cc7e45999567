#include "unison/logstats/svg.hpp"

#include <algorithm>
#include <cmath>
#include <ostream>

#include <fmt/format.h>

#include "unison/model/pitch.hpp"

namespace unison::logstats {

namespace {

constexpr const char* kLeftColour = "#e8412c";
constexpr const char* kRightColour = "#2c6be8";

std::string xml_escape(const std::string& s) {
  std::string o;
  for (char c : s) {
    switch (c) {
      case '<': o += "&lt;"; break;
      case '>': o += "&gt;"; break;
      case '&': o += "&amp;"; break;
      case '"': o += "&quot;"; break;
      default: o += c;
    }
  }
  return o;
}

}  // namespace

void write_svg(std::ostream& out, const GameLog& game, const std::vector<Event>& events,
               const SvgOptions& o) {
  const double m = Pitch::kMargin + 1.0;  // [m] drawn around the lines
  const double L = Pitch::kHalfLength, W = Pitch::kHalfWidth;
  const double header = 40.0;  // [px] title band
  const double width = 2 * (L + m) * o.scale, height = 2 * (W + m) * o.scale + header;
  auto X = [&](double x) { return (x + L + m) * o.scale; };
  auto Y = [&](double y) { return (y + W + m) * o.scale + header; };
  auto wanted = [&](Side s) { return o.side == Side::Neutral || o.side == s; };

  out << fmt::format(R"(<?xml version="1.0" encoding="UTF-8"?>
<svg xmlns="http://www.w3.org/2000/svg" version="1.1" width="{:.0f}" height="{:.0f}" viewBox="0 0 {:.0f} {:.0f}">
<defs>
<marker id="al" markerWidth="8" markerHeight="8" refX="7" refY="4" orient="auto"><path d="M0,0 L8,4 L0,8 z" fill="{}"/></marker>
<marker id="ar" markerWidth="8" markerHeight="8" refX="7" refY="4" orient="auto"><path d="M0,0 L8,4 L0,8 z" fill="{}"/></marker>
<marker id="as" markerWidth="8" markerHeight="8" refX="7" refY="4" orient="auto"><path d="M0,0 L8,4 L0,8 z" fill="#ffd700"/></marker>
</defs>
<rect x="0" y="0" width="{:.0f}" height="{:.0f}" fill="#ffffff"/>
<rect x="0" y="{:.0f}" width="{:.0f}" height="{:.0f}" fill="#3d8b37"/>
)",
                     width, height, width, height, kLeftColour, kRightColour, width, height, header, width,
                     height - header);
  // Title.
  out << fmt::format(
      R"(<text x="10" y="26" font-family="sans-serif" font-size="20"><tspan fill="{}">{} {}</tspan> - <tspan fill="{}">{} {}</tspan>  <tspan font-size="13" fill="#555">cycles 0-{}; arrows: passes (solid ok, dashed failed), shots (gold); grey: ball path</tspan></text>
)",
      kLeftColour, xml_escape(game.left_name), game.score_l, kRightColour, game.score_r,
      xml_escape(game.right_name), game.frames.empty() ? 0 : game.frames.back().time);

  // Heat maps: how often a player of the team stood in each cell during play_on.
  if (o.heat_map) {
    const int nx = static_cast<int>(std::ceil(2 * (L + m) / o.heat_cell));
    const int ny = static_cast<int>(std::ceil(2 * (W + m) / o.heat_cell));
    for (Side side : {Side::Left, Side::Right}) {
      if (!wanted(side)) continue;
      std::vector<int> cells(static_cast<std::size_t>(nx * ny), 0);
      for (const auto& f : game.frames) {
        if (f.mode != PlayMode::PlayOn) continue;
        for (int slot = side == Side::Left ? 0 : kMaxPlayers, e = slot + kMaxPlayers; slot < e; ++slot) {
          const auto& p = f.players[slot];
          if (p.state == 0) continue;
          const int cx = std::clamp(static_cast<int>((p.x + L + m) / o.heat_cell), 0, nx - 1);
          const int cy = std::clamp(static_cast<int>((p.y + W + m) / o.heat_cell), 0, ny - 1);
          ++cells[static_cast<std::size_t>(cy * nx + cx)];
        }
      }
      // Scale to the 95th percentile of the occupied cells: the goalkeeper's few cells would
      // otherwise wash out everyone else.
      std::vector<int> occupied;
      for (int c : cells)
        if (c > 0) occupied.push_back(c);
      int mx = 1;
      if (!occupied.empty()) {
        const auto nth = occupied.begin() + static_cast<std::ptrdiff_t>(occupied.size() * 95 / 100);
        std::nth_element(occupied.begin(), nth, occupied.end());
        mx = std::max(1, *nth);
      }
      out << fmt::format("<g fill=\"{}\">\n", side == Side::Left ? kLeftColour : kRightColour);
      for (int cy = 0; cy < ny; ++cy)
        for (int cx = 0; cx < nx; ++cx) {
          const int c = cells[static_cast<std::size_t>(cy * nx + cx)];
          if (c == 0) continue;
          const double a = 0.55 * std::min(1.0, static_cast<double>(c) / mx);
          out << fmt::format(
              "<rect x=\"{:.1f}\" y=\"{:.1f}\" width=\"{:.1f}\" height=\"{:.1f}\" "
              "fill-opacity=\"{:.3f}\"/>\n",
              cx * o.heat_cell * o.scale, cy * o.heat_cell * o.scale + header, o.heat_cell * o.scale,
              o.heat_cell * o.scale, a);
        }
      out << "</g>\n";
    }
  }

  // Pitch lines.
  out << "<g fill=\"none\" stroke=\"#ffffff\" stroke-width=\"1.5\">\n";
  out << fmt::format("<rect x=\"{:.1f}\" y=\"{:.1f}\" width=\"{:.1f}\" height=\"{:.1f}\"/>\n", X(-L), Y(-W),
                     2 * L * o.scale, 2 * W * o.scale);
  out << fmt::format("<line x1=\"{:.1f}\" y1=\"{:.1f}\" x2=\"{:.1f}\" y2=\"{:.1f}\"/>\n", X(0), Y(-W), X(0),
                     Y(W));
  out << fmt::format("<circle cx=\"{:.1f}\" cy=\"{:.1f}\" r=\"{:.1f}\"/>\n", X(0), Y(0),
                     Pitch::kCenterCircleR * o.scale);
  for (Side side : {Side::Left, Side::Right}) {
    for (const Rect& r : {Pitch::penalty_area(side), Pitch::goal_area(side)})
      out << fmt::format("<rect x=\"{:.1f}\" y=\"{:.1f}\" width=\"{:.1f}\" height=\"{:.1f}\"/>\n", X(r.min.x),
                         Y(r.min.y), (r.max.x - r.min.x) * o.scale, (r.max.y - r.min.y) * o.scale);
    const double gx = side == Side::Left ? -L - Pitch::kGoalDepth : L;
    out << fmt::format(
        "<rect x=\"{:.1f}\" y=\"{:.1f}\" width=\"{:.1f}\" height=\"{:.1f}\" stroke-width=\"2.5\"/>\n", X(gx),
        Y(-7.01), Pitch::kGoalDepth * o.scale, 14.02 * o.scale);
  }
  out << "</g>\n";

  // Ball path, one polyline per stretch of play_on.
  if (o.ball_path) {
    out << "<g fill=\"none\" stroke=\"#dddddd\" stroke-width=\"0.8\" stroke-opacity=\"0.7\">\n";
    std::string pts;
    auto flush = [&] {
      if (pts.find(' ') != std::string::npos) out << "<polyline points=\"" << pts << "\"/>\n";
      pts.clear();
    };
    for (const auto& f : game.frames) {
      if (f.mode != PlayMode::PlayOn) {
        flush();
        continue;
      }
      if (!pts.empty()) pts += ' ';
      pts += fmt::format("{:.1f},{:.1f}", X(f.ball.x), Y(f.ball.y));
    }
    flush();
    out << "</g>\n";
  }

  // Pass and shot arrows.
  out << "<g stroke-width=\"1.4\" fill=\"none\">\n";
  for (const auto& e : events) {
    if (!wanted(e.from.side)) continue;
    const bool left = e.from.side == Side::Left;
    if (e.type == EventType::Pass) {
      out << fmt::format(
          "<line x1=\"{:.1f}\" y1=\"{:.1f}\" x2=\"{:.1f}\" y2=\"{:.1f}\" stroke=\"{}\" "
          "marker-end=\"url(#{})\"{}>"
          "<title>{} pass {} -> {} at {}</title></line>\n",
          X(e.x1), Y(e.y1), X(e.x2), Y(e.y2), left ? kLeftColour : kRightColour, left ? "al" : "ar",
          e.success ? "" : " stroke-dasharray=\"4,3\" stroke-opacity=\"0.7\"", e.success ? "ok" : "failed",
          e.from.unum, e.to.unum, e.time1);
    } else if (e.type == EventType::Shoot) {
      out << fmt::format(
          "<line x1=\"{:.1f}\" y1=\"{:.1f}\" x2=\"{:.1f}\" y2=\"{:.1f}\" stroke=\"#ffd700\" "
          "stroke-width=\"{}\" "
          "marker-end=\"url(#as)\"><title>shot by {} {} at {}{}</title></line>\n",
          X(e.x1), Y(e.y1), X(e.x2), Y(e.y2), e.success ? 3.0 : 2.0, left ? "left" : "right", e.from.unum,
          e.time1, e.success ? " (goal)" : "");
    }
  }
  out << "</g>\n</svg>\n";
}

}  // namespace unison::logstats
