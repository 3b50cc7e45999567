#include "unison/coach/coach_client.hpp"

#include <netdb.h>
#include <sys/socket.h>

#include <algorithm>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <thread>
#include <variant>

#include "unison/protocol/server_messages.hpp"

namespace unison {

using Clock = std::chrono::steady_clock;

CoachClient::CoachClient(net::Transport& transport, net::Endpoint server, CoachOptions options,
                         std::array<RoleDemand, kMaxPlayers> roles, Logger& log)
    : transport_(transport),
      server_(std::move(server)),
      options_(std::move(options)),
      roles_(std::move(roles)),
      log_(log) {
  // Until (player_param ...) says otherwise: rcssserver's default 18 types.
  types_.resize(static_cast<std::size_t>(pp_.player_types));
  type_seen_.assign(types_.size(), false);
  used_count_.assign(types_.size(), 0);
}

void CoachClient::send(const std::string& text) {
  // rcssserver's coach parser wants the trailing NUL of a C string: without it every command is
  // answered by (warning message_not_null_terminated) (coach.cpp OnlineCoach::parseMsg).
  std::string datagram = text;
  datagram.push_back('\0');
  if (auto r = transport_.send(server_, datagram); !r) {
    log_.warn("net", "send failed: {}", r.error().to_string());
    return;
  }
  ++summary_.sent;
}

Expected<void> CoachClient::connect(const std::atomic<bool>* stop) {
  const std::string hello = "(init " + options_.team + " (version " + std::to_string(options_.version) + "))";
  std::optional<std::string> refused;
  for (int attempt = 0; attempt < options_.init_retries; ++attempt) {
    send(hello);
    const auto deadline = Clock::now() + std::chrono::milliseconds(options_.init_timeout_ms);
    bool retry = false;
    while (Clock::now() < deadline) {
      if (retry) {  // wait out this attempt before the next init
        std::this_thread::sleep_for(std::chrono::milliseconds(20));
        if (stop && stop->load()) return unexpected("stopped by a signal while connecting");
        continue;
      }
      if (stop && stop->load()) return unexpected("stopped by a signal while connecting");
      const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - Clock::now());
      auto dg =
          transport_.receive(std::clamp(left, std::chrono::milliseconds(1), std::chrono::milliseconds(100)));
      if (!dg) continue;
      ++summary_.datagrams;
      const std::string_view text(dg->data.data(), strnlen(dg->data.data(), dg->data.size()));
      auto msg = protocol::parse_server_message(text, options_.version);
      if (!msg) {
        ++summary_.garbage;
        continue;
      }
      if (const auto* e = std::get_if<protocol::ErrorMsg>(&*msg)) {
        refused = "server refused " + hello + ": (error " + e->text + ")";
        // The team's players may still be connecting (rcssserver wants one before the coach).
        if (e->text == "no_such_team") {
          log_.info("coach", "{}; trying again", *refused);
          retry = true;
          continue;
        }
        return unexpected(*refused);
      }
      if (const auto* init = std::get_if<protocol::InitReply>(&*msg); init && init->side) {
        server_ = dg->from;  // the coach's own port from now on
        side_ = *init->side;
        log_.info("coach", "{} coach connected as side {} (server port {})", options_.team, side_char(side_),
                  server_.port);
        send("(eye on)");
        return {};
      }
    }
  }
  if (refused) return unexpected(*refused + " (" + std::to_string(options_.init_retries) + " tries)");
  return unexpected("no reply from the server at " + server_.to_string() + " after " +
                    std::to_string(options_.init_retries) + " tries");
}

bool CoachClient::types_complete() const {
  return have_pp_ && !type_seen_.empty() &&
         std::all_of(type_seen_.begin(), type_seen_.end(), [](bool b) { return b; });
}

bool CoachClient::handle_datagram(std::string_view data) {
  ++summary_.datagrams;
  const auto nul = data.find('\0');  // rcssserver NUL-terminates its datagrams
  if (nul != std::string_view::npos) data = data.substr(0, nul);
  auto msg = protocol::parse_server_message(data, options_.version);
  if (!msg) {
    ++summary_.garbage;
    const auto level = summary_.garbage <= 10 ? LogLevel::Warn : LogLevel::Debug;
    log_.log(level, "coach", "dropped datagram #{} ({} bytes): {}", summary_.garbage, data.size(),
             msg.error().to_string());
    return false;
  }
  const auto valid_unum = [](Unum u) { return u >= 1 && u <= kMaxPlayers; };
  std::visit(
      [&](const auto& m) {
        using T = std::decay_t<decltype(m)>;
        if constexpr (std::is_same_v<T, protocol::InitReply>) {
          if (m.side) side_ = *m.side;
        } else if constexpr (std::is_same_v<T, protocol::ServerParamMsg>) {
          sp_ = m.params;
          synch_ = synch_ || sp_.synch_mode;
        } else if constexpr (std::is_same_v<T, protocol::PlayerParamMsg>) {
          pp_ = m.params;
          have_pp_ = true;
          const auto n = static_cast<std::size_t>(std::clamp(pp_.player_types, 1, 1000));
          types_.resize(n);
          type_seen_.resize(n, false);
          used_count_.resize(n, 0);
        } else if constexpr (std::is_same_v<T, protocol::PlayerTypeMsg>) {
          const int id = m.type.id;
          if (id < 0 || id >= 1000) return;
          const auto i = static_cast<std::size_t>(id);
          if (i >= types_.size()) {
            if (have_pp_) return;  // more types than player_param announced: ignore
            types_.resize(i + 1);
            type_seen_.resize(i + 1, false);
            used_count_.resize(i + 1, 0);
          }
          types_[i] = m.type;
          type_seen_[i] = true;
        } else if constexpr (std::is_same_v<T, protocol::SeeGlobal>) {
          if (m.look) return;
          ++summary_.see_globals;
          time_ = m.time;
          if (time_ > 0) kicked_off_ = true;
          if (time_ == 0) ++views_at_zero_;
          for (const auto& o : m.objects)
            if (o.name.kind == protocol::ObjectKind::Player && o.name.team == options_.team && o.name.unum &&
                valid_unum(*o.name.unum))
              team_.present[*o.name.unum - 1] = true;
        } else if constexpr (std::is_same_v<T, protocol::ClangVer>) {
          if (m.team == options_.team && valid_unum(m.unum)) team_.present[m.unum - 1] = true;
        } else if constexpr (std::is_same_v<T, protocol::Hear>) {
          if (m.from != protocol::Hear::From::Referee || !m.message) return;
          time_ = std::max(time_, m.time);
          if (time_ > 0) kicked_off_ = true;
          if (auto pm = play_mode_from_string(*m.message)) mode_ = *pm;
        } else if constexpr (std::is_same_v<T, protocol::ChangePlayerType>) {
          // The server's echo to the team (opponents' changes come without a type).
          if (!m.type || !valid_unum(m.unum)) return;
          team_.type[m.unum - 1] = *m.type;
          team_.substituted[m.unum - 1] = true;
        } else if constexpr (std::is_same_v<T, protocol::Ok>) {
          if (m.command != "change_player_type") return;
          std::istringstream in(m.rest);
          int u = 0, t = -1;
          if (!(in >> u >> t) || !valid_unum(u) || t < 0) return;
          ++summary_.changes_ok;
          team_.type[u - 1] = t;
          team_.substituted[u - 1] = true;
          if (kicked_off_) {
            ++subs_done_;
            if (static_cast<std::size_t>(t) < used_count_.size()) ++used_count_[t];
          }
          log_.debug("coach", "server: player {} is now type {}", u, t);
        } else if constexpr (std::is_same_v<T, protocol::Warning>) {
          ++summary_.warnings;
          warning_texts_.push_back(m.text);
          log_.warn("coach", "server: (warning {})", m.text);
        } else if constexpr (std::is_same_v<T, protocol::ErrorMsg>) {
          ++summary_.server_errors;
          log_.warn("coach", "server: (error {})", m.text);
        } else if constexpr (std::is_same_v<T, protocol::Think>) {
          synch_ = true;
          if (summary_.see_globals == 0 && time_ == 0) ++views_at_zero_;  // no view: count the cycles
          maybe_substitute();
          send("(done)");
          ++summary_.thinks;
        }
      },
      *msg);
  maybe_substitute();
  return true;
}

void CoachClient::maybe_substitute() {
  if (!options_.hetero || side_ == Side::Neutral || !types_complete()) return;
  if (kicked_off_ || time_ != 0 || mode_ == PlayMode::PlayOn) return;
  int present = 0;
  for (bool p : team_.present) present += p ? 1 : 0;
  const bool waited = views_at_zero_ >= options_.wait_cycles;
  if (present < kMaxPlayers && !waited) return;
  TeamTypes team = team_;
  if (present == 0) team.present.fill(true);  // no view of the team at all: try everyone, the server checks
  bool pending = false;
  for (const auto& r : roles_) {
    const int i = r.unum - 1;
    if (i < 0 || i >= kMaxPlayers) continue;
    if (requested_[i]) team.substituted[i] = true;  // in flight or done: not planned again
    // The goalie too when the server would otherwise hand it a type at kick-off.
    if (team.present[i] && !team.substituted[i] &&
        (r.need != RoleNeed::KeepDefault || !pp_.allow_mult_default_type))
      pending = true;
  }
  if (!pending) return;
  // Types of changes still in flight count for the capacities.
  if (assignment_)
    for (const auto& c : assignment_->changes)
      if (!team_.substituted[c.unum - 1]) team.type[c.unum - 1] = c.type;
  const SubstitutionRules rules = substitution_rules(pp_, sp_, time_, mode_, subs_done_, used_count_);
  TypeAssignment a = assign_player_types(types_, sp_, roles_, rules, team);
  if (auto ok = check_assignment(a, roles_, rules, team, static_cast<int>(types_.size())); !ok) {
    log_.error("coach", "assignment refused by the rule check: {}", ok.error().to_string());
    return;
  }
  for (const auto& r : roles_)
    if (r.unum >= 1 && r.unum <= kMaxPlayers && team.present[r.unum - 1]) requested_[r.unum - 1] = true;
  for (const auto& c : a.changes) {
    send("(change_player_type " + std::to_string(c.unum) + " " + std::to_string(c.type) + ")");
    ++summary_.changes_sent;
    log_.info("coach", "player {} ({}) -> type {} (score {:.3f}, +{:.3f})", c.unum, roles_[c.unum - 1].name,
              c.type, c.score, c.gain);
  }
  if (assignment_) {  // keep the earlier changes in the record
    std::vector<TypeChange> all = assignment_->changes;
    all.insert(all.end(), a.changes.begin(), a.changes.end());
    a.changes = std::move(all);
  }
  assignment_ = std::move(a);
  log_.info("coach", "assigned {} player types at cycle 0 ({} teammates seen, {} views)",
            assignment_->changes.size(), present, views_at_zero_);
  write_log();
}

void CoachClient::write_log() const {
  if (options_.log_dir.empty() || !assignment_) return;
  std::error_code ec;
  std::filesystem::create_directories(options_.log_dir, ec);
  const TypeScorer scorer(types_, sp_);
  nlohmann::json j;
  j["team"] = options_.team;
  j["side"] = std::string(1, side_char(side_));
  j["pt_max"] = pp_.pt_max;
  j["subs_max"] = pp_.subs_max;
  for (const auto& p : scorer.profiles()) {
    j["types"].push_back({{"id", p.id},
                          {"real_speed_max", p.real_speed_max},
                          {"sprint_distance", p.sprint_distance},
                          {"sustainable_speed", p.sustainable_speed},
                          {"stamina_drain", p.stamina_drain},
                          {"stamina_inc_max", p.stamina_inc_max},
                          {"extra_stamina", p.extra_stamina},
                          {"kickable_area", p.kickable_area},
                          {"speed_score", scorer.speed(p.id)},
                          {"stamina_score", scorer.stamina(p.id)},
                          {"kick_score", scorer.kick(p.id)}});
  }
  for (const auto& r : roles_) {
    const int i = r.unum - 1;
    j["roles"].push_back({{"unum", r.unum},
                          {"name", r.name},
                          {"need", std::string(role_need_name(r.need))},
                          {"priority", r.priority},
                          {"type", assignment_->types[i]},
                          {"score", assignment_->scores[i]}});
  }
  for (const auto& c : assignment_->changes)
    j["changes"].push_back({{"unum", c.unum}, {"type", c.type}, {"score", c.score}, {"gain", c.gain}});
  std::ofstream out(std::filesystem::path(options_.log_dir) / (options_.team + "-coach.json"));
  out << j.dump(1) << "\n";
}

CoachSummary CoachClient::run(const std::atomic<bool>* stop) {
  const auto start = Clock::now();
  auto last_heard = start;
  bool probed = false;
  // A server that sends the coach no view and no (think) (e.g. real-time mode without see_global):
  // after the time the views would have taken, assign to everyone and let the server check.
  const auto blind_wait = std::chrono::milliseconds(100 * options_.wait_cycles + 1000);
  const auto timeout = std::chrono::milliseconds(options_.server_timeout_ms);
  while (true) {
    if (stop && stop->load()) {
      send("(bye)");
      summary_.exit_reason = "stopped by a signal; said (bye)";
      break;
    }
    if (auto dg = transport_.receive(std::chrono::milliseconds(50))) {
      last_heard = Clock::now();
      probed = false;
      handle_datagram(dg->data);
      while (auto more = transport_.try_receive()) handle_datagram(more->data);
    }
    if (summary_.see_globals == 0 && summary_.thinks == 0 && !assignment_ &&
        Clock::now() - start > blind_wait) {
      views_at_zero_ = std::max(views_at_zero_, options_.wait_cycles);
      maybe_substitute();
    }
    const auto silent = Clock::now() - last_heard;
    if (!probed && silent > timeout / 2) {
      // A live server answers (ok eye on); a server that went away does not.
      send("(eye on)");
      probed = true;
    }
    if (silent > timeout) {
      summary_.exit_reason =
          "the server went away (no message for " + std::to_string(options_.server_timeout_ms) + " ms)";
      break;
    }
  }
  summary_.synch = synch_;
  return summary_;
}

}  // namespace unison
