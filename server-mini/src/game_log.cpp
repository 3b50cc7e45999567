#include "game_log.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <ctime>
#include <filesystem>

#include "player_sessions.hpp"
#include "protocol_versions.hpp"
#include "unison/server/server.hpp"

namespace unison::server {

namespace {

/// The rcg state bits of a player (rcssserver Player::state): a disabled player keeps only its
/// cards and the DISCARD mark; FOUL_CHARGED while frozen by a foul (v14, Match::foul_charged_shown).
std::uint32_t show_state(const PlayerState& p, const Discipline& d, bool foul_charged) {
  namespace ps = protocol::player_state;
  std::uint32_t cards = 0;
  if (d.cards >= 2)
    cards = ps::kRedCard;
  else if (d.cards == 1)
    cards = ps::kYellowCard;
  if (d.discarded) cards |= ps::kDiscard;
  if (!p.enabled) return cards;
  std::uint32_t s = ps::kStand | cards;
  if (p.goalie) s |= ps::kGoalie;
  if (p.last.kicked) s |= ps::kKick;
  if (p.last.kick_failed) s |= ps::kKickFault;
  if (p.last.catch_attempted && !p.last.catch_failed) s |= ps::kCatch;
  if (p.last.catch_failed) s |= ps::kCatchFault;
  if (p.last.tackled || p.tackle_cycles > 0) s |= ps::kTackle;
  if (p.last.tackle_failed) s |= ps::kTackleFault;
  if (foul_charged) s |= ps::kFoulCharged;
  if (p.collided_ball) s |= ps::kBallCollide;
  if (p.collided_player) s |= ps::kPlayerCollide;
  if (p.collided_post) s |= ps::kPostCollide;
  return s;
}

std::string date_prefix(const std::string& format, std::chrono::system_clock::time_point t) {
  const std::time_t tt = std::chrono::system_clock::to_time_t(t);
  std::tm tm{};
  localtime_r(&tt, &tm);
  char buf[128];
  const std::size_t n = std::strftime(buf, sizeof buf, format.c_str(), &tm);
  return std::string(buf, n);
}

/// "Left_S-vs-Right_S" ("Left_S" alone when no right team connected).
std::string teams_stem(const Match& m) {
  const TeamState& l = m.team(Side::Left);
  const TeamState& r = m.team(Side::Right);
  const std::string ln = l.name.empty() ? "null" : l.name;
  if (r.name.empty()) return fmt::format("{}_{}", ln, l.score);
  return fmt::format("{}_{}-vs-{}_{}", ln, l.score, r.name, r.score);
}

/// Renames a finished log from its temporary path to `dir`/`name`; returns the final path.
Expected<std::string> rename_log(const std::string& tmp_path, const std::string& dir,
                                 const std::string& name) {
  const std::string final_path = (std::filesystem::path(dir) / name).string();
  std::error_code ec;
  std::filesystem::rename(tmp_path, final_path, ec);
  if (ec) return unexpected(fmt::format("cannot rename {} to {}: {}", tmp_path, final_path, ec.message()));
  return final_path;
}

}  // namespace

std::string log_stem(const ServerParams& sp, std::chrono::system_clock::time_point start, const Match& m,
                     bool text_log) {
  const bool fixed = text_log ? sp.text_log_fixed : sp.game_log_fixed;
  if (fixed) return text_log ? sp.text_log_fixed_name : sp.game_log_fixed_name;
  const bool dated = text_log ? sp.text_log_dated : sp.game_log_dated;
  return (dated ? date_prefix(sp.log_date_format, start) : std::string{}) + teams_stem(m);
}

protocol::TeamScores team_scores(const Match& m) {
  protocol::TeamScores ts;
  ts.left = m.team(Side::Left).name.empty() ? "null" : m.team(Side::Left).name;
  ts.right = m.team(Side::Right).name.empty() ? "null" : m.team(Side::Right).name;
  ts.score_l = m.team(Side::Left).score;
  ts.score_r = m.team(Side::Right).score;
  return ts;
}

protocol::ShowRecord build_show(const Match& m, const PlayerSessions& sessions) {
  protocol::ShowRecord show;
  show.time = m.time();
  show.ball = {m.ball().pos.x, m.ball().pos.y, m.ball().vel.x, m.ball().vel.y};
  std::vector<const PlayerState*> order;
  for (const auto& p : m.players()) order.push_back(&p);
  std::sort(order.begin(), order.end(), [](const PlayerState* a, const PlayerState* b) {
    if (a->id.side != b->id.side) return a->id.side == Side::Left;
    return a->id.unum < b->id.unum;
  });
  const SensorState none;
  for (const PlayerState* p : order) {
    protocol::ShowPlayer sp;
    sp.id = p->id;
    sp.type = p->type_id;
    sp.state = show_state(*p, m.discipline(p->id), m.foul_charged_shown(p->id));
    sp.x = p->pos.x;
    sp.y = p->pos.y;
    sp.vx = p->vel.x;
    sp.vy = p->vel.y;
    sp.body = p->body.deg();
    sp.neck = p->neck.deg();
    const PlayerSession* session = sessions.find(p->id);
    const SensorState* s = session ? &session->sensor : &none;
    if (s->point_target && s->arm_expires > 0)
      sp.point = protocol::ShowPoint{s->point_target->x, s->point_target->y};
    sp.high_quality = s->quality == ViewQuality::High;
    sp.view_width = view_width_deg(*s);
    sp.focus_point = protocol::ShowFocusPoint{s->focus_dist, s->focus_dir};
    sp.stamina = p->stamina;
    sp.effort = p->effort;
    sp.recovery = p->recovery;
    sp.capacity = p->capacity;
    sp.focus = s->attention;
    sp.counts.kick = p->counts.kick;
    sp.counts.dash = p->counts.dash;
    sp.counts.turn = p->counts.turn;
    sp.counts.catch_ = p->counts.catch_;
    sp.counts.move = p->counts.move;
    sp.counts.turn_neck = p->counts.turn_neck;
    sp.counts.change_view = s->change_view;
    sp.counts.say = s->say;
    sp.counts.tackle = p->counts.tackle;
    sp.counts.pointto = s->pointto;
    sp.counts.attentionto = s->attentionto;
    sp.counts.change_focus = s->change_focus;
    show.players.push_back(sp);
  }
  return show;
}

GameLog::GameLog(const Options& options, const Match& match, const std::vector<PlayerType>& types)
    : options_(options), match_(match), types_(types) {}

Expected<void> GameLog::open(std::chrono::system_clock::time_point start) {
  start_time_ = start;
  const ServerParams& sp = options_.server;
  std::error_code ec;
  if (sp.game_logging) {
    rcg_dir_ = sp.game_log_dir;
    std::filesystem::create_directories(rcg_dir_, ec);
    log_suffix_rcg_ = sp.game_log_compression > 0 ? ".rcg.gz" : ".rcg";
    rcg_tmp_path_ = (std::filesystem::path(rcg_dir_) / ("incomplete" + log_suffix_rcg_)).string();
    logio::RcgWriterOptions wo;
    wo.version = sp.game_log_version == 5 ? 5 : 6;
    wo.compression = sp.game_log_compression > 0 ? logio::Compression::Gzip : logio::Compression::None;
    if (sp.game_log_compression > 0)
      wo.gzip_level = std::clamp(sp.game_log_compression, 1, static_cast<int>(kMaxCompressionLevel));
    auto w = logio::RcgWriter::open(rcg_tmp_path_, wo);
    if (!w) return unexpected(w.error());
    rcg_.emplace(std::move(*w));
    auto r = rcg_->write_server_param(protocol::serialize(sp, kParamsForMonitor));
    if (r) r = rcg_->write_player_param(protocol::serialize(options_.player));
    for (const PlayerType& t : types_)
      if (r) r = rcg_->write_player_type(protocol::serialize(t, kParamsForMonitor));
    if (!r) return unexpected(r.error());
  }
  if (sp.text_logging) {
    rcl_dir_ = sp.text_log_dir;
    std::filesystem::create_directories(rcl_dir_, ec);
    log_suffix_rcl_ = sp.text_log_compression > 0 ? ".rcl.gz" : ".rcl";
    rcl_tmp_path_ = (std::filesystem::path(rcl_dir_) / ("incomplete" + log_suffix_rcl_)).string();
    auto w = logio::RclWriter::open(
        rcl_tmp_path_, sp.text_log_compression > 0 ? logio::Compression::Gzip : logio::Compression::None);
    if (!w) return unexpected(w.error());
    rcl_.emplace(std::move(*w));
  }
  return {};
}

Expected<std::string> GameLog::close() {
  if (closed_) return std::string{};
  closed_ = true;
  std::string final_rcg;
  const Match& m = match_;
  if (rcg_) {
    const std::string result =
        fmt::format("(result {} {})", date_prefix("%Y%m%d%H%M", start_time_), teams_stem(m));
    auto r = rcg_->write_msg(protocol::MsgRecord{m.time(), 1, result});
    if (r) r = rcg_->write_team(protocol::TeamRecord{m.time(), team_scores(m)});
    auto c = rcg_->close();
    rcg_.reset();
    if (!r) return unexpected(r.error());
    if (!c) return unexpected(c.error());
    auto renamed = rename_log(rcg_tmp_path_, rcg_dir_,
                              log_stem(options_.server, start_time_, m, false) + log_suffix_rcg_);
    if (!renamed) return unexpected(renamed.error());
    final_rcg = *renamed;
  }
  if (rcl_) {
    auto c = rcl_->close();
    rcl_.reset();
    if (!c) return unexpected(c.error());
    auto renamed = rename_log(rcl_tmp_path_, rcl_dir_,
                              log_stem(options_.server, start_time_, m, true) + log_suffix_rcl_);
    if (!renamed) return unexpected(renamed.error());
  }
  return final_rcg;
}

void GameLog::player_said(const PlayerSession& from, std::string_view text) {
  if (!rcl_) return;
  logio::RclRecord r;
  r.time = match_.time();
  r.stime = match_.stoppage();
  r.kind = logio::RclKind::Recv;
  r.sender = logio::RclSender::Player;
  r.team = from.team;
  r.unum = from.id.unum;
  r.message = std::string(text);
  (void)rcl_->write(r);
}

void GameLog::referee(const RefereeEvent& e) {
  if (!rcl_ || !e.heard) return;
  logio::RclRecord r;
  r.time = e.time;
  r.stime = e.stoppage;
  r.kind = logio::RclKind::Referee;
  r.message = e.message;
  (void)rcl_->write(r);
}

void GameLog::message(Cycle time, std::string text) {
  if (rcg_) (void)rcg_->write_msg(protocol::MsgRecord{time, 1, std::move(text)});
}

void GameLog::write_show(const PlayerSessions& sessions) {
  if (!rcg_) return;
  const Match& m = match_;
  if (!pending_modes_.empty()) {
    // Only the latest change since the last show is written, with the show's time (rcssserver:
    // "(playmode 1 kick_off_l)", and at half time only "(playmode 3001 kick_off_r)").
    if (!last_mode_written_ || *last_mode_written_ != pending_modes_.back()) {
      (void)rcg_->write_playmode(protocol::PlaymodeRecord{m.time(), pending_modes_.back()});
      last_mode_written_ = pending_modes_.back();
    }
    pending_modes_.clear();
  }
  const protocol::TeamScores ts = team_scores(m);
  if (!last_team_written_ || !(*last_team_written_ == ts)) {
    (void)rcg_->write_team(protocol::TeamRecord{m.time(), ts});
    last_team_written_ = ts;
  }
  (void)rcg_->write_show(build_show(m, sessions));
}

}  // namespace unison::server
