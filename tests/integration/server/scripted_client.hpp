#pragma once
// A scripted test player for the server integration tests: connects over UDP, moves to a fixed
// position before each kick-off, then every cycle either chases the ball and kicks it at the
// opponent goal (the two players of its team nearest the ball) or waits; answers every (think)
// with one datagram ending in (done). It reads only (fullstate ...) (the server runs with
// fullstate_l/_r on), so its commands are a pure function of what the server sent: two runs on
// the same seed give the same commands.

#include <poll.h>
#include <sys/socket.h>

#include <algorithm>
#include <atomic>
#include <charconv>
#include <cmath>
#include <numbers>
#include <optional>
#include <string>
#include <string_view>
#include <thread>
#include <vector>

#include <fmt/core.h>

#include "unison/net/udp_transport.hpp"
#include "unison/protocol/server_messages.hpp"

namespace unison::test {

class ScriptedClient {
 public:
  ScriptedClient(std::string team, bool goalie, net::Endpoint server)
      : team_(std::move(team)), goalie_(goalie), init_port_(std::move(server)) {}

  /// Sends (init) and waits for the reply; true when accepted.
  bool connect() {
    auto t = net::UdpTransport::open(net::UdpOptions{"127.0.0.1", 0, 65536, false});
    if (!t) return false;
    sock_.emplace(std::move(*t));
    std::string init = fmt::format("(init {} (version 18){})", team_, goalie_ ? " (goalie)" : "");
    init.push_back('\0');
    (void)sock_->send(init_port_, init);
    for (int i = 0; i < 100; ++i) {
      auto d = sock_->receive(std::chrono::milliseconds(50));
      if (!d) continue;
      const std::string_view text = d->data.c_str();
      if (text.starts_with("(init ")) {
        server_ = d->from;
        side_ = text[6] == 'l' ? Side::Left : Side::Right;
        unum_ = std::atoi(text.data() + 8);
        return true;
      }
      if (text.starts_with("(error")) return false;
    }
    return false;
  }

  void start() {
    thread_ = std::thread([this] { loop(); });
  }
  void stop() {
    stop_ = true;
    if (thread_.joinable()) thread_.join();
  }
  ~ScriptedClient() { stop(); }

  [[nodiscard]] int thinks() const { return thinks_; }
  [[nodiscard]] bool saw_time_over() const { return time_over_; }
  [[nodiscard]] Side side() const { return side_; }
  [[nodiscard]] Unum unum() const { return unum_; }

 private:
  void loop() {
    // Reads the socket's descriptor directly: one poll(2) per wake-up, then every waiting
    // datagram with non-blocking recv(2) (UdpTransport::receive costs a failed read, a poll and
    // a read per datagram). Only the latest (fullstate) before a (think) is parsed, and only
    // for what act() uses: the commands stay a pure function of what the server sent.
    const int fd = sock_->poll_descriptor();
    std::vector<char> buf(65536);
    std::string fullstate;
    bool fresh = false;
    while (!stop_) {
      pollfd p{fd, POLLIN, 0};
      if (::poll(&p, 1, 20) <= 0) continue;
      for (;;) {
        const ssize_t n = ::recv(fd, buf.data(), buf.size() - 1, MSG_DONTWAIT);
        if (n < 0) break;
        buf[static_cast<std::size_t>(n)] = '\0';
        const std::string_view text = buf.data();  // up to the server's trailing NUL
        if (text.starts_with("(fullstate ")) {
          fullstate.assign(text);
          fresh = true;
        } else if (text.starts_with("(think)")) {
          if (fresh) {
            if (auto f = parse_fullstate(fullstate)) fs_ = std::move(*f);
            fresh = false;
          }
          ++thinks_;
          act();
        } else if (text.find("referee time_over") != std::string_view::npos) {
          time_over_ = true;
        }
      }
    }
  }

  /// What act() reads of a (fullstate ...): the play mode, the ball's position and every
  /// player's side, number, position and body direction (the same doubles as
  /// protocol::parse_server_message gives: both read them with std::from_chars).
  struct FsPlayer {
    Side side = Side::Left;
    Unum unum = 0;
    double x = 0.0, y = 0.0, body = 0.0;
  };
  struct Fs {
    std::string play_mode;
    double ball_x = 0.0, ball_y = 0.0;
    std::vector<FsPlayer> players;
  };
  static std::optional<Fs> parse_fullstate(std::string_view t) {
    Fs f;
    auto numbers = [&t](std::size_t at, double* out, int n) -> bool {
      const char* p = t.data() + at;
      const char* end = t.data() + t.size();
      for (int i = 0; i < n; ++i) {
        while (p < end && *p == ' ') ++p;
        const auto r = std::from_chars(p, end, out[i]);
        if (r.ec != std::errc{}) return false;
        p = r.ptr;
      }
      return true;
    };
    const std::size_t pm = t.find("(pmode ");
    if (pm == std::string_view::npos) return std::nullopt;
    const std::size_t pm_end = t.find(')', pm);
    if (pm_end == std::string_view::npos) return std::nullopt;
    f.play_mode.assign(t.substr(pm + 7, pm_end - pm - 7));
    const std::size_t b = t.find("((b) ", pm_end);
    if (b == std::string_view::npos) return std::nullopt;
    double ball[2];
    if (!numbers(b + 5, ball, 2)) return std::nullopt;
    f.ball_x = ball[0];
    f.ball_y = ball[1];
    for (std::size_t at = t.find("((p ", b); at != std::string_view::npos; at = t.find("((p ", at + 4)) {
      FsPlayer p;
      p.side = t[at + 4] == 'l' ? Side::Left : Side::Right;
      int unum = 0;
      const auto r = std::from_chars(t.data() + at + 6, t.data() + t.size(), unum);
      if (r.ec != std::errc{}) return std::nullopt;
      p.unum = static_cast<Unum>(unum);
      const std::size_t close = t.find(')', at + 4);
      if (close == std::string_view::npos) return std::nullopt;
      double v[5];  // x y vx vy body
      if (!numbers(close + 1, v, 5)) return std::nullopt;
      p.x = v[0];
      p.y = v[1];
      p.body = v[4];
      f.players.push_back(p);
    }
    return f;
  }

  void send(std::string cmds) {
    cmds += "(done)";
    cmds.push_back('\0');
    (void)sock_->send(server_, cmds);
  }

  /// Home position in the own-side frame (x < 0 is the own half).
  [[nodiscard]] std::pair<double, double> home() const {
    if (goalie_) return {-50.0, 0.0};
    const int i = unum_ - 2;  // 0..9
    return {-4.0 - 8.0 * (i / 4), -21.0 + 14.0 * (i % 4)};
  }

  void act() {
    if (!fs_) return send("");
    const Fs& f = *fs_;
    const bool set_up = f.play_mode == "before_kick_off" || f.play_mode.starts_with("goal_l") ||
                        f.play_mode.starts_with("goal_r");
    if (set_up) {
      // One (move) per set-up phase, so the command counters do not depend on how long the
      // server waited for the other clients.
      if (!moved_) {
        moved_ = true;
        const auto [x, y] = home();
        return send(fmt::format("(move {} {})", x, y));
      }
      return send("");
    }
    moved_ = false;
    const FsPlayer* me = nullptr;
    for (const auto& p : f.players)
      if (p.side == side_ && p.unum == unum_) me = &p;
    if (!me) return send("");
    const double bx = f.ball_x, by = f.ball_y;
    auto dist_to_ball = [&](const FsPlayer& p) { return std::hypot(bx - p.x, by - p.y); };
    int closer = 0;
    for (const auto& p : f.players)
      if (p.side == side_ && (p.unum != unum_) && dist_to_ball(p) < dist_to_ball(*me)) ++closer;
    const double d = dist_to_ball(*me);
    const double goal_x = side_ == Side::Left ? 52.5 : -52.5;
    auto rel = [&](double tx, double ty) {
      double a = std::atan2(ty - me->y, tx - me->x) * 180.0 / std::numbers::pi - me->body;
      while (a > 180.0) a -= 360.0;
      while (a < -180.0) a += 360.0;
      return a;
    };
    if (d < 1.0) return send(fmt::format("(kick 100 {:.1f})", rel(goal_x, 0.0)));
    if (closer >= 2) return send("(turn 0)");
    const double a = rel(bx, by);
    if (std::fabs(a) > 12.0) return send(fmt::format("(turn {:.1f})", a));
    return send("(dash 100)");
  }

  std::string team_;
  bool goalie_;
  net::Endpoint init_port_;
  net::Endpoint server_;
  std::optional<net::UdpTransport> sock_;
  Side side_ = Side::Left;
  Unum unum_ = 0;
  std::optional<Fs> fs_;
  bool moved_ = false;
  std::atomic<bool> stop_{false};
  std::atomic<int> thinks_{0};
  std::atomic<bool> time_over_{false};
  std::thread thread_;
};

}  // namespace unison::test
