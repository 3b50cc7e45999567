#include "unison/app/player_client.hpp"

#include <fstream>

#include <netdb.h>
#include <sys/socket.h>

#include <cstring>
#include <thread>
#include <variant>

namespace unison {

using Clock = std::chrono::steady_clock;

namespace {
WorldModelConfig wm_config(const PlayerOptions& o) {
  WorldModelConfig c;
  c.protocol_version = o.version;
  c.gaussian_see = o.gaussian_see;
  return c;
}
}  // namespace

PlayerClient::PlayerClient(net::Transport& transport, net::Endpoint server, PlayerOptions options,
                           const FormationSet& formations, Logger& log,
                           std::unique_ptr<coordination::Coordinator> coordinator)
    : transport_(transport),
      server_(std::move(server)),
      options_(std::move(options)),
      log_(log),
      wm_(wm_config(options_)),
      brain_(formations, options_.strategy) {
  if (options_.strategy == Strategy::Paper) {
    if (!coordinator && !options_.models_dir.empty()) {
      auto c = make_coordinator(formations, options_.models_dir);
      if (c)
        coordinator = std::move(*c);
      else
        log_.warn("client", "paper strategy unavailable ({}); playing default", c.error().to_string());
    }
    if (coordinator && !coordinator->has_dynamics())
      log_.warn("client", "no dynamics model: stuck detection off");
    brain_.set_coordinator(std::move(coordinator));
  }
  brain_.set_comm(options_.comm);
  wm_.set_team_name(options_.team);
  wm_.set_identity(Side::Left, options_.unum.value_or(0), options_.goalie);
}

void PlayerClient::send(const std::string& text) {
  // A C string, trailing NUL included, as librcsc sends it: rcssserver (v8+) answers every
  // datagram without one with (warning message_not_null_terminated) (Player::parseMsg), one
  // more datagram for each player every cycle.
  datagram_.assign(text);
  datagram_.push_back('\0');
  if (auto r = transport_.send(server_, datagram_); !r) {
    log_.warn("net", "send failed: {}", r.error().to_string());
    return;
  }
  ++summary_.sent;
}

Expected<void> PlayerClient::connect(const std::atomic<bool>* stop) {
  std::string hello;
  if (options_.unum) {
    hello = "(reconnect " + options_.team + " " + std::to_string(*options_.unum) + ")";
  } else {
    hello = "(init " + options_.team + " (version " + std::to_string(options_.version) + ")" +
            (options_.goalie ? " (goalie)" : "") + ")";
  }
  for (int attempt = 0; attempt < options_.init_retries; ++attempt) {
    send(hello);
    const auto deadline = Clock::now() + std::chrono::milliseconds(options_.init_timeout_ms);
    while (Clock::now() < deadline) {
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
      if (const auto* e = std::get_if<protocol::ErrorMsg>(&*msg))
        return unexpected("server refused " + hello + ": (error " + e->text + ")");
      if (std::holds_alternative<protocol::InitReply>(*msg) ||
          std::holds_alternative<protocol::ReconnectReply>(*msg)) {
        server_ = dg->from;  // the player's own port from now on
        wm_.update(*msg);
        if (options_.unum) wm_.set_identity(wm_.side(), *options_.unum, options_.goalie);
        connected_ = true;
        log_.info("client", "{} {} connected as {} {} (server port {})", options_.team,
                  options_.goalie ? "goalie" : "player", side_char(wm_.side()), wm_.unum(), server_.port);
        if (options_.gaussian_see) send("(gaussian_see)");
        if (!options_.ready_file.empty() && !std::ofstream(options_.ready_file))
          log_.warn("client", "cannot create the ready file {}", options_.ready_file);
        if (!options_.log_dir.empty()) {
          auto dl = DecisionLog::open(options_.log_dir, options_.team, wm_.unum());
          if (dl)
            dlog_.emplace(std::move(*dl));
          else
            log_.warn("client", "no decision log: {}", dl.error().to_string());
          if (options_.transcript) {
            const std::string path =
                options_.log_dir + "/" + options_.team + "-" + std::to_string(wm_.unum()) + ".msgs";
            transcript_.open(path);
            if (!transcript_) log_.warn("client", "cannot write the transcript {}", path);
            transcript_ << "# version " << options_.version << " gaussian " << options_.gaussian_see
                        << " comm " << options_.comm << " goalie " << options_.goalie << "\n< " << text
                        << "\n";
          }
        }
        return {};
      }
    }
  }
  return unexpected("no reply from the server at " + server_.to_string() + " after " +
                    std::to_string(options_.init_retries) + " tries");
}

std::vector<protocol::PlayerCommand> PlayerClient::commands_of(const Decision& d, bool synch) {
  std::vector<protocol::PlayerCommand> cmds;
  if (d.body) std::visit([&](const auto& b) { cmds.emplace_back(b); }, *d.body);
  if (d.neck) cmds.emplace_back(*d.neck);
  if (d.view) cmds.emplace_back(protocol::ChangeView{*d.view, std::nullopt});
  if (d.say) cmds.emplace_back(protocol::Say{*d.say, true});
  if (synch) cmds.emplace_back(protocol::Done{});
  return cmds;
}

void PlayerClient::act() {
  decided_sense_ = sense_count_;
  decide_by_.reset();
  const Decision d = brain_.decide(wm_);
  const auto cmds = commands_of(d, synch_);
  const std::string text = protocol::to_string(cmds);
  if (!text.empty()) send(text);
  if (transcript_.is_open()) write_transcript('>', text);
  brain_.note_sent(wm_, d.body);
  wm_.on_commands_sent(d.body, d.neck);
  ++summary_.decisions;
  if (dlog_) dlog_->write(wm_, d, text);
}

void PlayerClient::write_transcript(char direction, std::string_view text) {
  // One line per datagram: a line break inside one (whitespace to the S-expression parser) is
  // written as a space, so that a replay reads the same datagrams.
  transcript_ << direction << ' ';
  for (const char ch : text) transcript_ << (ch == '\n' || ch == '\r' ? ' ' : ch);
  transcript_ << '\n';
}

bool PlayerClient::handle_datagram(std::string_view data) {
  ++summary_.datagrams;
  // rcssserver NUL-terminates its datagrams: read up to the first NUL.
  const auto nul = data.find('\0');
  if (nul != std::string_view::npos) data = data.substr(0, nul);
  if (transcript_.is_open()) write_transcript('<', data);
  auto msg = protocol::parse_server_message(data, options_.version);
  if (!msg) {
    ++summary_.garbage;
    const auto level = summary_.garbage <= 10 ? LogLevel::Warn : LogLevel::Debug;
    log_.log(level, "client", "dropped datagram #{} ({} bytes): {}", summary_.garbage, data.size(),
             msg.error().to_string());
    return false;
  }
  if (const auto* sp = std::get_if<protocol::ServerParamMsg>(&*msg)) synch_ = synch_ || sp->params.synch_mode;
  if (const auto* e = std::get_if<protocol::ErrorMsg>(&*msg)) {
    ++summary_.server_errors;
    log_.warn("client", "server: (error {})", e->text);
    return true;
  }
  if (std::holds_alternative<protocol::Think>(*msg)) {
    synch_ = true;
    // One datagram per cycle, ending in (done), even when nothing was decided.
    if (decided_sense_ != sense_count_ && sense_count_ > 0) {
      act();
    } else {
      send("(done)");
    }
    return true;
  }
  if (!options_.comm) {
    // The "no communication" condition: what teammates say never reaches the world model.
    if (const auto* h = std::get_if<protocol::Hear>(&*msg); h && h->from == protocol::Hear::From::Teammate) {
      ++summary_.muted_hears;
      return true;
    }
  }
  wm_.update(*msg);
  if (std::holds_alternative<protocol::SenseBody>(*msg)) {
    ++sense_count_;
    if (!synch_) decide_by_ = Clock::now() + std::chrono::milliseconds(options_.realtime_wait_ms);
  } else if (const auto* see = std::get_if<protocol::See>(&*msg)) {
    if (!synch_ && decided_sense_ != sense_count_ && see->time == wm_.time()) act();
  }
  return true;
}

RunSummary PlayerClient::run(const std::atomic<bool>* stop) {
  summary_.synch = synch_;
  auto last_heard = Clock::now();
  while (true) {
    if (stop && stop->load()) {
      send("(bye)");
      summary_.exit_reason = "stopped by a signal; said (bye)";
      break;
    }
    auto wait = std::chrono::milliseconds(50);
    if (decide_by_) {
      const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(*decide_by_ - Clock::now());
      wait = std::clamp(left, std::chrono::milliseconds(0), wait);
    }
    auto dg = transport_.receive(wait);
    if (dg) {
      last_heard = Clock::now();
      handle_datagram(dg->data);
      // The rest of the burst the transport already holds (UDP reads a burst with one
      // recvmmsg); whatever arrives later wakes the next receive(), which waits before reading,
      // so no read that finds nothing is made per wake-up.
      while (transport_.has_queued()) {
        auto more = transport_.try_receive();
        if (!more) break;
        handle_datagram(more->data);
      }
    }
    if (!synch_ && decide_by_ && Clock::now() >= *decide_by_ && decided_sense_ != sense_count_) act();
    if (Clock::now() - last_heard > std::chrono::milliseconds(options_.server_timeout_ms)) {
      summary_.exit_reason =
          "the server went away (no message for " + std::to_string(options_.server_timeout_ms) + " ms)";
      break;
    }
  }
  summary_.synch = synch_;
  if (dlog_) dlog_->flush();
  if (transcript_.is_open()) transcript_.flush();
  return summary_;
}

}  // namespace unison
