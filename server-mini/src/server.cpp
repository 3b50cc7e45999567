#include "unison/server/server.hpp"

#include <fmt/core.h>

#include <algorithm>

#include "coach/online_coach_port.hpp"
#include "coach/trainer_port.hpp"
#include "command_executor.hpp"
#include "cycle_scheduler.hpp"
#include "game_log.hpp"
#include "handshake.hpp"
#include "hearing.hpp"
#include "monitor/monitor_port.hpp"
#include "player_sessions.hpp"
#include "protocol_versions.hpp"
#include "unison/server/player_types.hpp"

namespace unison::server {

namespace {

/// Each generator draws its own stream of the seed (match physics, see noise, comm faults), so
/// that drawing more of one (a see) never shifts another (the match).
constexpr std::uint64_t kSensorStreamSalt = 0x5e5503u;
constexpr std::uint64_t kFaultStreamSalt = 0xfa017u;
/// The player-type seed reported as player::random_seed when none was given, drawn from the seed;
/// rcssserver's random_seed is a non-negative int.
constexpr std::uint64_t kTypeSeedSalt = 0x7e7e5u;
constexpr std::uint64_t kRandomSeedMask = 0x7fffffffu;

std::uint64_t clock_seed() {
  return static_cast<std::uint64_t>(std::chrono::system_clock::now().time_since_epoch().count());
}

}  // namespace

Server::Server(const Options& options, std::unique_ptr<net::Transport> player_port, SocketFactory new_socket,
               const Clock& clock)
    : options_(options),
      clock_(clock),
      new_socket_(std::move(new_socket)),
      seed_(options.mini.seed >= 0 ? static_cast<std::uint64_t>(options.mini.seed) : clock_seed()),
      match_rng_(seed_),
      sensor_rng_(seed_ ^ kSensorStreamSalt),
      fault_rng_(seed_ ^ kFaultStreamSalt) {
  // rcssserver reports the seed it actually used in (player_param (random_seed N)), also when it
  // drew one itself (fixtures: random_seed 1797140429); so do we.
  if (options_.player.random_seed < 0)
    options_.player.random_seed = static_cast<int>((seed_ ^ kTypeSeedSalt) & kRandomSeedMask);
  types_ = generate_player_types(options_.server, options_.player,
                                 static_cast<std::uint64_t>(options_.player.random_seed));
  match_ = std::make_unique<Match>(options_.server, match_rng_, types_);
  // rcssserver Stadium::init: in coach mode without coach_w_referee all referees are deleted
  // (nothing reacts to goals, the ball leaving the field, time ...): the trainer runs the game.
  if (!options_.server.coach || options_.server.coach_w_referee) match_->add_default_rules();
  Match& m = *match_;
  MatchControl& control = *this;
  log_ = std::make_unique<GameLog>(options_, m, types_);
  sessions_ = std::make_unique<PlayerSessions>(options_, m, types_);
  hearing_ = std::make_unique<Hearing>(options_, m, *sessions_, *log_, fault_rng_, stats_);
  trainer_ = std::make_unique<TrainerPort>(options_, m, types_, *sessions_, *hearing_, *log_, control,
                                           new_socket_, stats_);
  coaches_ = std::make_unique<OnlineCoachPort>(options_, m, types_, *sessions_, books_, control, new_socket_,
                                               stats_);
  monitors_ = std::make_unique<MonitorPort>(options_, m, types_, *sessions_, *trainer_, control, stats_);
  handshake_ = std::make_unique<Handshake>(options_, m, *sessions_, *monitors_, books_, *log_,
                                           std::move(player_port), new_socket_, stats_);
  executor_ = std::make_unique<CommandExecutor>(options_, m, *sessions_, *hearing_, *trainer_, *coaches_,
                                                *log_, stats_);
  scheduler_ = std::make_unique<CycleScheduler>(options_, clock_, m,
                                                ScheduledParts{*handshake_, *sessions_, *executor_, *hearing_,
                                                               *trainer_, *coaches_, *monitors_, control},
                                                sensor_rng_, stats_);
}

Server::~Server() { (void)close_logs(); }

void Server::set_coach_port(std::unique_ptr<net::Transport> port) { coaches_->set_port(std::move(port)); }
void Server::set_trainer_port(std::unique_ptr<net::Transport> port) { trainer_->set_port(std::move(port)); }

Expected<void> Server::open_logs(std::chrono::system_clock::time_point start) { return log_->open(start); }
Expected<std::string> Server::close_logs() { return log_->close(); }

int Server::poll() { return scheduler_->poll(); }
void Server::wait_for_datagrams(Clock::TimePoint until) { scheduler_->wait_for_datagrams(until); }
void Server::send_sensors(bool think) { scheduler_->send_sensors(think); }
void Server::run_synch_cycle() { scheduler_->run_synch_cycle(); }
void Server::finish_synch_cycle() { scheduler_->finish_synch_cycle(); }
void Server::run_realtime_cycle() { scheduler_->run_realtime_cycle(); }

Expected<std::string> Server::run(const std::function<bool()>& should_stop) {
  scheduler_->run(should_stop);
  return close_logs();
}

const TeamRegistry& Server::registry() const { return sessions_->registry(); }
const std::vector<Breakdown>& Server::breakdowns() const { return hearing_->breakdowns(); }
int Server::connected_players() const { return sessions_->connected(); }
net::Endpoint Server::player_endpoint() const { return handshake_->init_port().local_endpoint(); }
const SensorState* Server::sensor_state(PlayerId id) const { return sessions_->sensor_state(id); }
bool Server::has_trainer() const { return trainer_->connected(); }

void Server::publish_events(bool immediate) {
  Match& m = *match_;
  hearing_->note_recoveries(m.recoveries());
  for (RefereeEvent& e : m.take_events()) {
    log_->referee(e);
    if (e.mode) {
      log_->mode_changed(*e.mode);
      if (*e.mode == PlayMode::PlayOn) coaches_->play_on_started(e.time);
    }
    if (e.heard) {
      // The trainer hears the referee as (hear referee T msg) with its ear on; online coaches
      // as (hear T referee msg), both at once.
      trainer_->hear_referee(e);
      coaches_->hear(referee_hear_message(e));
    }
    if (immediate) {
      // A trainer's or monitor's change is heard by the players at once (between their
      // (think) and the next sense_body), not with the next sensors.
      if (e.heard)
        for (const auto& c : sessions_->all())
          if (c->connected) c->send(referee_hear_message(e));
    } else {
      hearing_->referee_spoke(std::move(e));
    }
  }
  // The referee's kick-off (Stadium::kickOff from the auto kick-off) assigns the player types;
  // a trainer's (change_mode kick_off_l) does not (only kickOff() does it).
  if (!immediate) assign_types_at_kick_off();
}

void Server::assign_types_at_kick_off() {
  // Stadium::kickOff at time 0 runs Team::assignPlayerTypes once.
  const PlayMode md = match_->mode();
  if (types_assigned_ || match_->time() != 0 || (md != PlayMode::KickOffLeft && md != PlayMode::KickOffRight))
    return;
  types_assigned_ = true;
  for (Side side : {Side::Left, Side::Right}) {
    std::optional<Unum> goalie;
    for (const auto& c : sessions_->all())
      if (c->id.side == side && c->goalie) goalie = c->id.unum;
    TypeBook& book = books_[side == Side::Left ? 0 : 1];
    for (const auto& [unum, type] : book.assign_default_types(options_.player, options_.server, goalie)) {
      if (!match_->player(PlayerId{side, unum})) continue;
      // The book already counted it; change the player and tell everyone.
      const TypeBook saved = book;
      substitute(PlayerId{side, unum}, type);
      book = saved;
    }
  }
}

void Server::substitute(PlayerId id, int type) {
  PlayerState* p = match_->player(id);
  if (!p || type < 0 || type >= static_cast<int>(types_.size())) return;
  books_[id.side == Side::Left ? 0 : 1].substitute(id.unum, type, match_->time());
  // Player::substitute: the new type, recoverAll (stamina, effort, recovery, capacity) and the
  // cards cleared.
  const PlayerType& t = types_[static_cast<std::size_t>(type)];
  p->type_id = t.id;
  p->stamina = options_.server.stamina_max;
  p->recovery = 1.0;
  p->effort = t.effort_max;
  p->capacity = options_.server.stamina_capacity;
  match_->clear_cards(id);
  for (const auto& c : sessions_->all()) {
    if (c->id == id) c->hear_cap_our = c->hear_cap_opp = options_.server.hear_max;
    if (!c->connected || c->sensor.version < kVersionChangePlayerType) continue;
    c->send(change_player_type_message(id, type, c->id.side));
  }
  coaches_->announce_substitution(id, type);
}

void Server::step() {
  Match& m = *match_;
  const Cycle before = m.time();
  const PlayMode mode_before = m.mode();
  m.step();
  ++stats_.steps;
  scheduler_->count_step();
  sessions_->advance_arms();
  hearing_->end_step();
  publish_events(false);
  if (m.time() != before) hearing_->update_faults();
  if (!kicked_off_ && m.mode() != PlayMode::BeforeKickOff) {
    // The match proper starts here: restart every generator and the see schedule from the
    // seed, so that how long the clients took to connect (steps before the kick-off, which
    // draw noise for their turns) does not change the match. Same seed + same commands after
    // the kick-off => same rcg.
    kicked_off_ = true;
    match_rng_ = SeededRng(seed_);
    sensor_rng_ = SeededRng(seed_ ^ kSensorStreamSalt);
    fault_rng_ = SeededRng(seed_ ^ kFaultStreamSalt);
    scheduler_->restart_see_schedule();
  }
  // rcssserver writes no show for a step that starts or ends before the kick-off: the log
  // starts at "(show 1", has no show 3000 (half time) and resumes at "(playmode 3001 kick_off_r)".
  if (mode_before != PlayMode::BeforeKickOff && m.mode() != PlayMode::BeforeKickOff)
    log_->write_show(*sessions_);
  monitors_->send_shows();
}

}  // namespace unison::server
