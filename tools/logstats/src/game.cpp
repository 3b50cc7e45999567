#include "unison/logstats/game.hpp"

#include <algorithm>
#include <cstdio>
#include <string_view>

#include "unison/logio/rcg.hpp"
#include "unison/logio/rcl.hpp"

namespace unison::logstats {

std::size_t frame_after(const std::vector<Frame>& frames, Cycle time, int stime) {
  const auto it = std::upper_bound(frames.begin(), frames.end(), std::pair{time, stime},
                                   [](const std::pair<Cycle, int>& key, const Frame& f) {
                                     return key < std::pair{f.time, f.stime};
                                   });
  return static_cast<std::size_t>(it - frames.begin());
}

namespace {

/// Collects the frames of an rcg.
class FrameCollector : public logio::RcgVisitor {
 public:
  explicit FrameCollector(GameLog& game, bool lenient) : game_(game), lenient_(lenient) {}

  void on_header(int version) override { game_.version = version; }
  void on_server_param(std::string_view, const Expected<protocol::ServerParamMsg>& parsed,
                       std::size_t) override {
    if (parsed) game_.server = parsed->params;
  }
  void on_player_type(std::string_view, const Expected<protocol::PlayerTypeMsg>& parsed,
                      std::size_t) override {
    if (!parsed || parsed->type.id < 0 || parsed->type.id > 255) return;
    const auto id = static_cast<std::size_t>(parsed->type.id);
    if (game_.player_types.size() <= id) game_.player_types.resize(id + 1);
    game_.player_types[id] = parsed->type;
  }
  void on_playmode(const protocol::PlaymodeRecord& r, std::size_t) override { mode_ = r.mode; }
  void on_team(const protocol::TeamRecord& r, std::size_t) override {
    game_.left_name = r.teams.left;
    game_.right_name = r.teams.right;
    game_.score_l = r.teams.score_l;
    game_.score_r = r.teams.score_r;
  }
  void on_msg(const protocol::MsgRecord& r, std::size_t line) override {
    if (r.text.starts_with("(result ")) game_.result = r.text;
    if (r.text.starts_with("(comm_breakdown ")) {
      CommBreakdown b;
      if (std::sscanf(r.text.c_str(), "(comm_breakdown %d %d)", &b.start, &b.end) == 2 && b.end >= b.start)
        game_.breakdowns.push_back(b);
      else
        game_.warnings.push_back({game_.rcg_path + ":" + std::to_string(line) +
                                  ": bad comm_breakdown message '" + r.text + "', ignored"});
    }
  }
  void on_show(const protocol::ShowRecord& r, std::size_t line) override {
    Frame f;
    f.time = r.time;
    if (!game_.frames.empty() && game_.frames.back().time == r.time) f.stime = game_.frames.back().stime + 1;
    f.mode = mode_;
    f.score_l = game_.score_l;
    f.score_r = game_.score_r;
    f.ball = {r.ball.x, r.ball.y, r.ball.vx, r.ball.vy};
    f.line = line;
    for (const auto& p : r.players) {
      if (p.id.unum < 1 || p.id.unum > kMaxPlayers || p.id.side == Side::Neutral) continue;
      auto& slot = f.players[static_cast<std::size_t>(slot_of(p.id.side, p.id.unum))];
      slot.state = p.state;
      slot.x = static_cast<float>(p.x);
      slot.y = static_cast<float>(p.y);
      slot.vx = static_cast<float>(p.vx);
      slot.vy = static_cast<float>(p.vy);
      slot.body = static_cast<float>(p.body);
      slot.type = static_cast<std::uint8_t>(std::clamp(p.type, 0, 255));
    }
    // A show older than the last one (a damaged log) would break the clock's order: skip it.
    if (!game_.frames.empty() && f.time < game_.frames.back().time) {
      game_.warnings.push_back({game_.rcg_path + ":" + std::to_string(line) + ": show " +
                                std::to_string(r.time) + " goes back in time, skipped"});
      return;
    }
    game_.frames.push_back(f);
  }
  void on_bad_line(const logio::RcgBadLine& bad) override {
    if (lenient_) game_.warnings.push_back({bad.error.to_string()});
  }

 private:
  GameLog& game_;
  bool lenient_;
  PlayMode mode_ = PlayMode::Null;
};

/// True when `message` holds the command `(name` followed by a space or ')'.
bool has_command(std::string_view message, std::string_view name) {
  for (std::size_t pos = message.find(name); pos != std::string_view::npos;
       pos = message.find(name, pos + 1)) {
    const std::size_t end = pos + name.size();
    if (end < message.size() && (message[end] == ' ' || message[end] == ')' || message[end] == '\t'))
      return true;
  }
  return false;
}

class CommandCollector : public logio::RclVisitor {
 public:
  explicit CommandCollector(GameLog& game) : game_(game) {}
  void on_record(const logio::RclRecord& r, std::size_t line) override {
    if (r.kind == logio::RclKind::Referee) {
      game_.referee.push_back({r.time, r.stime, r.message});
      return;
    }
    if (r.kind != logio::RclKind::Recv || r.sender != logio::RclSender::Player) return;
    Side side = Side::Neutral;
    if (r.team == game_.left_name)
      side = Side::Left;
    else if (r.team == game_.right_name)
      side = Side::Right;
    if (side == Side::Neutral || r.unum < 1 || r.unum > kMaxPlayers) {
      // A client the server refused (a third team, a 12th player) is logged too: a warning, unless
      // no player of the rcl belongs to this rcg at all (checked by finish()).
      if (!first_unknown_)
        first_unknown_ = Error{
            "team '" + r.team + "' is not in the rcg (" + game_.left_name + " vs " + game_.right_name + ")",
            game_.rcl_path + ":" + std::to_string(line)};
      ++unknown_;
      return;
    }
    ++known_;
    const PlayerId who{side, r.unum};
    const std::string_view m = r.message;
    auto add = [&](CommandKind k) { game_.commands.push_back({r.time, r.stime, who, k, line}); };
    if (has_command(m, "(kick")) add(CommandKind::Kick);
    if (has_command(m, "(tackle")) add(CommandKind::Tackle);
    if (has_command(m, "(catch")) add(CommandKind::Catch);
    if (has_command(m, "(bye")) add(CommandKind::Bye);
  }
  /// The rcl's error, if it belongs to another match; else adds a warning for unknown senders.
  std::optional<Error> finish() {
    if (unknown_ > 0 && known_ == 0) return first_unknown_;
    if (unknown_ > 0)
      game_.warnings.push_back(
          {first_unknown_->to_string() + " (" + std::to_string(unknown_) + " record(s) ignored)"});
    return std::nullopt;
  }

 private:
  std::optional<Error> first_unknown_;
  std::size_t unknown_ = 0, known_ = 0;
  GameLog& game_;
};

}  // namespace

Expected<GameLog> load_game(const std::string& rcg_path, const std::string& rcl_path,
                            const LoadOptions& options) {
  GameLog game;
  game.rcg_path = rcg_path;
  FrameCollector frames(game, options.lenient);
  logio::RcgReadOptions ro;
  ro.stop_on_error = !options.lenient;
  auto summary = logio::read_rcg(rcg_path, frames, ro);
  if (!summary) {
    Error e = summary.error();
    if (e.where.empty()) e.where = rcg_path;
    return unexpected(std::move(e));
  }
  if (game.frames.empty()) return unexpected("no show records", rcg_path);
  if (!rcl_path.empty()) {
    game.rcl_path = rcl_path;
    CommandCollector commands(game);
    auto rs = logio::read_rcl(rcl_path, commands);
    if (!rs) {
      Error e = rs.error();
      if (e.where.empty()) e.where = rcl_path;
      return unexpected(std::move(e));
    }
    if (auto e = commands.finish()) return unexpected(*e);
  }
  return game;
}

}  // namespace unison::logstats
