// The strategies a player can choose: one row each (enum value, name, how to make it).
#include "unison/decision/strategy.hpp"

#include <array>
#include <string>

#include "default_strategy.hpp"
#include "paper_strategy.hpp"
#include "solo_strategy.hpp"

namespace unison {
namespace {

using Coord = std::unique_ptr<coordination::Coordinator>;

struct StrategyRow {
  Strategy kind;
  std::string_view name;
  std::unique_ptr<PlayStrategy> (*make)(Coord);
};

constexpr std::array<StrategyRow, 3> kStrategies{{
    {Strategy::Paper, "paper",
     [](Coord c) -> std::unique_ptr<PlayStrategy> { return std::make_unique<PaperStrategy>(std::move(c)); }},
    {Strategy::Default, "default",
     [](Coord) -> std::unique_ptr<PlayStrategy> { return std::make_unique<DefaultStrategy>(); }},
    {Strategy::Solo, "solo",
     [](Coord) -> std::unique_ptr<PlayStrategy> { return std::make_unique<SoloStrategy>(); }},
}};

const StrategyRow& row_of(Strategy s) {
  for (const auto& r : kStrategies)
    if (r.kind == s) return r;
  return kStrategies[1];  // Default
}

}  // namespace

std::string_view strategy_name(Strategy s) { return row_of(s).name; }

Expected<Strategy> parse_strategy(std::string_view s) {
  std::string expected;
  for (std::size_t i = 0; i < kStrategies.size(); ++i) {
    if (kStrategies[i].name == s) return kStrategies[i].kind;
    expected += (i == 0                        ? ""
                 : i + 1 == kStrategies.size() ? " or "
                                               : ", ") +
                std::string(kStrategies[i].name);
  }
  return unexpected("unknown strategy '" + std::string(s) + "' (expected " + expected + ")");
}

std::unique_ptr<PlayStrategy> make_strategy(Strategy s, Coord coordinator) {
  return row_of(s).make(std::move(coordinator));
}

}  // namespace unison
