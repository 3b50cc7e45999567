#include "unison/model/task.hpp"

#include <array>
#include <string>
#include <utility>

namespace unison {
namespace {
constexpr std::array<std::pair<Task, std::string_view>, 14> kNames{{
    {Task::NoOperation, "no_operation"},
    {Task::GetUnstuck, "get_unstuck"},
    {Task::Shoot2Goal, "shoot2goal"},
    {Task::Pass2Player, "pass2player"},
    {Task::Dribble, "dribble"},
    {Task::ClearBall, "clear_ball"},
    {Task::Go2Ball, "go2ball"},
    {Task::ReceivePass, "receive_pass"},
    {Task::Offer4Pass, "offer4pass"},
    {Task::Block, "block"},
    {Task::Mark, "mark"},
    {Task::Goalie, "goalie"},
    {Task::GoHome, "gohome"},
    {Task::SetPlay, "set_play"},
}};
}  // namespace

std::string_view task_name(Task t) {
  for (const auto& [k, n] : kNames)
    if (k == t) return n;
  return "no_operation";
}

Expected<Task> parse_task(std::string_view s) {
  for (const auto& [k, n] : kNames)
    if (n == s) return k;
  return unexpected("unknown task '" + std::string(s) + "'");
}

bool is_ball_handling(Task t) {
  return t == Task::Go2Ball || t == Task::Shoot2Goal || t == Task::Pass2Player || t == Task::Dribble ||
         t == Task::ClearBall;
}

}  // namespace unison
