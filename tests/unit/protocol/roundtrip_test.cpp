// Seeded randomized round trips: parse(to_string(x)) == x for every message kind, thousands each;
// the full parameter lists of the monitor/rcg are reproduced byte for byte; malformed input is
// refused with an error that names the position.

#include <gtest/gtest.h>

#include <cstdio>
#include <random>
#include <string>

#include "fixture_lines.hpp"
#include "unison/protocol/client_messages.hpp"
#include "unison/protocol/server_messages.hpp"

namespace unison::protocol {
namespace {

constexpr int kRounds = 3000;

struct Gen {
  std::mt19937_64 rng;
  explicit Gen(std::uint64_t seed) : rng(seed) {}
  int i(int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(rng); }
  bool b() { return i(0, 1) == 1; }
  /// A number with at most 6 significant digits, so that its ostream text reads back exactly.
  double d() {
    static constexpr double kScale[] = {1, 10, 100, 1000, 1e4};
    return i(-99999, 99999) / kScale[i(0, 4)];
  }
  std::optional<double> od() { return b() ? std::optional<double>(d()) : std::nullopt; }
  std::string word() {
    static const char* kWords[] = {"HELIOS_A", "Gold-L", "x", "team_19", "A.b/c:<=>?@[]^"};
    return kWords[i(0, 4)];
  }
  std::string msg() {
    static const char* kMsgs[] = {"PaihsN", "BJ-l4 ah6f", "", "(pt -OD--)", "a b c"};
    return kMsgs[i(0, 4)];
  }
};

ObjectName random_name(Gen& g, bool global) {
  ObjectName n;
  n.kind = static_cast<ObjectKind>(g.i(0, 4));
  if (!global && n.kind != ObjectKind::Line) n.out_of_view = g.i(0, 5) == 0;
  if (n.out_of_view) return n;
  if (n.kind == ObjectKind::Player) {
    if (g.b()) {
      n.team = g.word();
      if (g.b()) {
        n.unum = g.i(1, 11);
        n.goalie = g.b();
      }
    }
  } else if (n.kind != ObjectKind::Ball) {
    static const char* kIds[] = {"c", "c t", "r b", "g l t", "t l 10", "p r c", "l", "b 0"};
    n.id = kIds[g.i(0, 7)];
  }
  return n;
}

See random_see(Gen& g) {
  See s;
  s.time = g.i(0, 6000);
  const int n = g.i(0, 30);
  for (int k = 0; k < n; ++k) {
    SeenObject o;
    o.name = random_name(g, false);
    o.dir = g.i(-180, 180);
    const int form = g.i(0, 5);  // 1, 2, 3, 4, 6, 7 numbers
    if (form >= 1) o.dist = g.d();
    if (form == 2) o.point_dir = g.d();
    if (form >= 3) o.dist_chg = g.d(), o.dir_chg = g.d();
    if (form >= 4) o.body = g.d(), o.head = g.d();
    if (form == 5) o.point_dir = g.d();
    o.tackle = g.i(0, 3) == 0;
    o.kick = !o.tackle && g.i(0, 3) == 0;
    s.objects.push_back(o);
  }
  return s;
}

SeeGlobal random_see_global(Gen& g) {
  SeeGlobal s;
  s.time = g.i(0, 6000);
  s.look = g.b();
  const int n = g.i(0, 25);
  for (int k = 0; k < n; ++k) {
    GlobalObject o;
    o.name = random_name(g, true);
    o.x = g.d();
    o.y = g.d();
    const int form = g.i(0, 3);
    if (form >= 1) o.vx = g.d(), o.vy = g.d();
    if (form >= 2) o.body = g.d(), o.neck = g.d();
    if (form == 3) o.point_dir = g.d();
    o.tackle = g.i(0, 3) == 0;
    o.kick = g.i(0, 3) == 0;
    o.foul = g.i(0, 3) == 0;
    o.card = static_cast<Card>(g.i(0, 2));
    s.objects.push_back(o);
  }
  return s;
}

SenseBody random_sense_body(Gen& g) {
  SenseBody b;
  b.time = g.i(0, 6000);
  b.view_quality = static_cast<ViewQuality>(g.i(0, 1));
  b.view_width = static_cast<ViewWidth>(g.i(0, 2));
  b.stamina = g.d();
  b.effort = g.d();
  b.stamina_capacity = g.od();
  b.speed = g.d();
  b.speed_dir = g.d();
  b.head_angle = g.d();
  for (int* c : {&b.kick, &b.dash, &b.turn, &b.say, &b.turn_neck, &b.catch_count, &b.move, &b.change_view})
    *c = g.i(0, 9999);
  if (g.b()) b.change_focus = g.i(0, 999);
  b.arm = ArmState{g.i(0, 5), g.i(0, 20), g.d(), g.d(), g.i(0, 99)};
  if (g.b()) b.focus_target = PlayerId{g.b() ? Side::Left : Side::Right, g.i(1, 11)};
  b.focus_count = g.i(0, 99);
  b.tackle_expires = g.i(0, 10);
  b.tackle_count = g.i(0, 99);
  b.collision_ball = g.b();
  b.collision_player = g.b();
  b.collision_post = g.b();
  if (g.b()) {
    b.foul_charged = g.i(0, 5);
    b.card = static_cast<Card>(g.i(0, 2));
  }
  if (g.b()) b.focus_point_dist = g.d(), b.focus_point_dir = g.d();
  return b;
}

Fullstate random_fullstate(Gen& g) {
  Fullstate f;
  f.time = g.i(0, 6000);
  f.play_mode = g.b() ? "play_on" : "kick_in_l";
  f.view_quality = static_cast<ViewQuality>(g.i(0, 1));
  f.view_width = static_cast<ViewWidth>(g.i(0, 2));
  for (int k = g.i(8, 9); k > 0; --k) f.counts.push_back(g.i(0, 999));
  f.arm = ArmState{g.i(0, 5), g.i(0, 20), g.d(), g.d(), g.i(0, 99)};
  f.score_left = g.i(0, 9);
  f.score_right = g.i(0, 9);
  f.ball_x = g.d(), f.ball_y = g.d(), f.ball_vx = g.d(), f.ball_vy = g.d();
  for (int k = g.i(0, 22); k > 0; --k) {
    FullstatePlayer p;
    p.side = g.b() ? Side::Left : Side::Right;
    p.unum = g.i(1, 11);
    p.goalie = g.b();
    p.type = g.i(0, 17);
    p.x = g.d(), p.y = g.d(), p.vx = g.d(), p.vy = g.d(), p.body = g.d(), p.neck = g.d();
    if (g.b()) p.point_dist = g.d(), p.point_dir = g.d();
    p.tackle = g.i(0, 3) == 0;
    p.kick = g.i(0, 3) == 0;
    p.foul = g.i(0, 3) == 0;
    p.card = static_cast<Card>(g.i(0, 2));
    if (g.b()) p.focus_dist = g.d(), p.focus_dir = g.d();
    p.stamina = g.d(), p.effort = g.d(), p.recovery = g.d();
    p.capacity = g.od();
    f.players.push_back(p);
  }
  return f;
}

Hear random_hear(Gen& g) {
  Hear h;
  h.time = g.i(0, 6000);
  h.from = static_cast<Hear::From>(g.i(0, 6));
  switch (h.from) {
    case Hear::From::Referee:
      h.time_after_sender = g.b();
      h.message = "play_on";
      h.quoted = false;
      break;
    case Hear::From::Self: h.message = g.msg(); break;
    case Hear::From::Player:
      h.dir = g.d();
      h.message = g.msg();
      break;
    case Hear::From::Teammate:
    case Hear::From::Opponent:
      if (h.from == Hear::From::Teammate) h.unum = g.i(1, 11);
      if (g.b()) h.dir = g.d(), h.message = g.msg();  // else the short form
      break;
    case Hear::From::Coach:
      h.sender = g.b() ? "online_coach_left" : "online_coach_right";
      if (g.b()) {
        h.message = "(freeform \"x\")";
        h.quoted = false;
      } else {
        h.message = g.msg();
      }
      break;
    case Hear::From::ObservedPlayer:
      h.sender = g.word();
      h.unum = g.i(1, 11);
      h.goalie = g.b();
      h.message = g.msg();
      break;
  }
  return h;
}

template <typename T>
void expect_server_round_trip(const T& x, int& n) {
  const ServerMessage m{x};
  const std::string text = to_string(m);
  auto back = parse_server_message(text);
  ASSERT_TRUE(back) << back.error().message << "\n" << text;
  ASSERT_TRUE(*back == m) << text << "\n" << to_string(*back);
  ++n;
}

TEST(RandomRoundTrip, ServerMessages) {
  Gen g(20240519);
  int see = 0, sb = 0, fs = 0, hear = 0, sg = 0, other = 0;
  for (int r = 0; r < kRounds; ++r) {
    expect_server_round_trip(random_see(g), see);
    expect_server_round_trip(random_sense_body(g), sb);
    expect_server_round_trip(random_fullstate(g), fs);
    expect_server_round_trip(random_hear(g), hear);
    expect_server_round_trip(random_see_global(g), sg);
    expect_server_round_trip(InitReply{Side::Left, g.i(1, 11), "before_kick_off"}, other);
    expect_server_round_trip(
        InitReply{g.b() ? std::optional<Side>(Side::Right) : std::nullopt, std::nullopt, "ok"}, other);
    expect_server_round_trip(ReconnectReply{g.b() ? Side::Left : Side::Right, "play_on"}, other);
    expect_server_round_trip(
        ChangePlayerType{g.i(1, 11), g.b() ? std::optional<int>(g.i(0, 17)) : std::nullopt}, other);
    expect_server_round_trip(Score{g.i(0, 6000), g.i(0, 9), g.i(0, 9)}, other);
    expect_server_round_trip(ClangVer{g.word(), g.i(1, 11), g.b(), g.i(1, 8), g.i(1, 8)}, other);
    expect_server_round_trip(Ok{"change_player_type", std::to_string(g.i(1, 11)) + " 3"}, other);
    expect_server_round_trip(ErrorMsg{"illegal_command_form"}, other);
    expect_server_round_trip(Warning{"moving_to_opponent_field"}, other);
    expect_server_round_trip(Think{}, other);
    ServerParamMsg spm;
    spm.params.ball_decay = g.d();
    spm.params.synch_mode = g.b();
    spm.params.half_time = g.i(0, 9999);
    spm.params.team_l_start = g.msg();
    spm.version = std::vector<int>{18, 19, kParamsForMonitor}[static_cast<std::size_t>(g.i(0, 2))];
    expect_server_round_trip(spm, other);
    PlayerTypeMsg pt;
    pt.type.id = g.i(0, 17);
    pt.type.kickable_margin = g.d();
    pt.version = g.b() ? 18 : 19;
    expect_server_round_trip(pt, other);
    PlayerParamMsg pp;
    pp.params.random_seed = g.i(-1, 2000000000);
    expect_server_round_trip(pp, other);
  }
  std::printf(
      "random server round trips: see %d, sense_body %d, fullstate %d, hear %d, see_global/ok look %d, other "
      "%d\n",
      see, sb, fs, hear, sg, other);
}

PlayerCommand random_player_command(Gen& g) {
  switch (g.i(0, 22)) {
    case 0: return PlayerInit{g.word(), g.b() ? std::optional<double>(g.i(15, 19)) : std::nullopt, g.b()};
    case 1: return Reconnect{g.word(), g.i(1, 11)};
    case 2: return Bye{};
    case 3: {
      Dash d;
      if (g.b()) {
        d.power = g.d();
        d.dir = g.od();
      } else {
        if (g.b()) d.left = LegDash{g.d(), g.d()};
        d.right = LegDash{g.d(), g.d()};
      }
      return d;
    }
    case 4: return Turn{g.d()};
    case 5: return TurnNeck{g.d()};
    case 6: return Kick{g.d(), g.d()};
    case 7: return Tackle{g.d(), g.b() ? std::optional<bool>(g.b()) : std::nullopt};
    case 8: return Catch{g.d()};
    case 9: return Move{g.d(), g.d()};
    case 10: return Say{g.msg(), true};
    case 11:
      return ChangeView{static_cast<ViewWidth>(g.i(0, 2)),
                        g.b() ? std::optional<ViewQuality>(ViewQuality::Low) : std::nullopt};
    case 12: return ChangeFocus{g.d(), g.d()};
    case 13: return g.b() ? AttentionTo{} : AttentionTo{std::string(g.b() ? "our" : "opp"), g.i(1, 11)};
    case 14: return g.b() ? PointTo{} : PointTo{g.d(), g.d()};
    case 15: return SenseBodyRequest{};
    case 16: return ScoreRequest{};
    case 17: return Done{};
    case 18: {
      Ear e;
      e.on = g.b();
      if (g.b()) e.team = g.b() ? "our" : "opp";
      if (g.b()) e.mode = g.b() ? "partial" : "complete";
      return e;
    }
    case 19: return Clang{g.i(1, 8), g.i(1, 8)};
    case 20: return SynchSee{};
    case 21: return Compression{g.i(0, 9)};
    default: return GaussianSee{};
  }
}

CoachCommand random_coach_command(Gen& g, CoachKind kind) {
  switch (g.i(0, 15)) {
    case 0:
      return CoachInit{kind == CoachKind::Online ? std::optional<std::string>(g.word()) : std::nullopt,
                       std::string("18")};
    case 1: return Done{};
    case 2: return Bye{};
    case 3:
      return CoachChangePlayerType{
          kind == CoachKind::Trainer ? std::optional<std::string>("HELIOS_A") : std::nullopt, g.i(1, 11),
          g.i(0, 17)};
    case 4: return CoachSay{g.b() ? "(freeform \"(pt -OD--------)\")" : "\"hello\""};
    case 5: return Eye{g.b()};
    case 6: {
      Ear e;
      e.parenthesized = false;
      e.on = g.b();
      return e;
    }
    case 7: return Look{};
    case 8: return CheckBall{};
    case 9: return TeamNames{};
    case 10: return Start{};
    case 11: return Recover{};
    case 12: return ChangeMode{"play_on"};
    case 13: {
      TrainerMove m;
      m.ball = g.b();
      if (!m.ball) m.team = "GoldL", m.unum = g.i(1, 11);
      m.x = g.d();
      m.y = g.d();
      const int form = g.i(0, 2);
      if (form >= 1) m.dir = g.d();
      if (form == 2) m.vx = g.d(), m.vy = g.d();
      return m;
    }
    case 14: return Compression{g.i(0, 9)};
    default: return Reconnect{g.word(), std::nullopt};
  }
}

TEST(RandomRoundTrip, ClientCommands) {
  Gen g(777);
  int player = 0, coach = 0;
  for (int r = 0; r < kRounds * 8; ++r) {
    std::vector<PlayerCommand> cmds;
    for (int k = g.i(1, 5); k > 0; --k) cmds.push_back(random_player_command(g));
    const std::string text = to_string(cmds);
    auto back = parse_player_commands(text);
    ASSERT_TRUE(back) << back.error().message << "\n" << text;
    ASSERT_TRUE(*back == cmds) << text;
    player += static_cast<int>(cmds.size());

    const CoachKind kind = g.b() ? CoachKind::Online : CoachKind::Trainer;
    std::vector<CoachCommand> cc{random_coach_command(g, kind)};
    const std::string ct = to_string(cc);
    auto cb = parse_coach_commands(ct, kind);
    ASSERT_TRUE(cb) << cb.error().message << "\n" << ct;
    ASSERT_TRUE(*cb == cc) << ct;
    ++coach;
  }
  std::printf("random client round trips: %d player commands, %d coach/trainer commands\n", player, coach);
}

// The monitor and the rcg get all 202 server parameters; serializing with kParamsForMonitor
// reproduces them byte for byte (and a v18 trainer/player list with version 18, see the golden test).
TEST(Params, MonitorAndRcgListsAreReproduced) {
  int checked = 0;
  for (const std::string file :
       {"/rcssserver-19/monitor/monitor-v5.txt.gz", "/rcssserver-19/monitor/monitor-v4.txt.gz",
        "/rcssserver-19/logs/20261213053638-HELIOS_A_2-vs-HELIOS_B_2.rcg.gz"}) {
    int lines = 0;
    ASSERT_TRUE(testing::for_each_line(std::string(UNISON_FIXTURES_DIR) + file, [&](const std::string& line) {
      if (++lines > 40) return;
      const std::size_t p = line.find("(server_param ");
      const std::size_t q = line.find("(player_type ");
      const std::size_t r = line.find("(player_param ");
      const std::size_t at = p != std::string::npos ? p : q != std::string::npos ? q : r;
      if (at == std::string::npos || (at != 0 && line[at - 1] != ' ')) return;
      const std::string text = line.substr(at);
      auto m = parse_server_message(text, kParamsForMonitor);
      ASSERT_TRUE(m) << m.error().message;
      if (p != std::string::npos) {
        ASSERT_EQ(std::get<ServerParamMsg>(*m).version, kParamsForMonitor);
        ASSERT_EQ(serialize(std::get<ServerParamMsg>(*m).params, kParamsForMonitor), text);
      }
      if (q != std::string::npos) {
        ASSERT_EQ(std::get<PlayerTypeMsg>(*m).version, 19);
      }
      EXPECT_EQ(to_string(*m), text);
      ++checked;
    })) << file;
  }
  // The defaults serialize to the same list a default v18 player receives (modulo values).
  const std::string v18 = serialize(ServerParams{}, 18);
  const std::string v19 = serialize(ServerParams{}, 19);
  EXPECT_EQ(v18.find("dist_noise_rate"), std::string::npos);
  EXPECT_NE(v19.find("(dist_noise_rate 0.0125)"), std::string::npos);
  EXPECT_EQ(v19.find("max_monitors"), std::string::npos);
  EXPECT_NE(serialize(ServerParams{}, kParamsForMonitor).find("(coach_msg_file \"\")"), std::string::npos);
  std::printf("monitor/rcg parameter messages reproduced byte for byte: %d\n", checked);
  EXPECT_GE(checked, 60);
}

TEST(Errors, NameTheOffendingTokenAndPosition) {
  EXPECT_EQ(parse_player_commands("(dash abc)").error().message, "expected a power at offset 6, got 'abc'");
  EXPECT_EQ(parse_player_commands("(turn 10)(fly 3)").error().message, "unknown command 'fly' at offset 10");
  EXPECT_EQ(parse_player_commands("(kick 10)").error().message,
            "expected a direction at offset 8, got end of list");
  EXPECT_EQ(parse_server_message("(see 1 ((f c) 1 2 3 4 5))").error().message,
            "expected 1, 2, 3, 4, 6 or 7 numbers after the object name at offset 7, got '((f c) 1 2 3 4 5)'");
  EXPECT_EQ(parse_server_message("(sense_body 3 (view_mode high huge))").error().message,
            "expected narrow, normal or wide at offset 30, got 'huge'");
  EXPECT_EQ(parse_server_message("(server_param (no_such 1))").error().message,
            "unknown parameter 'no_such' at offset 14");
  EXPECT_FALSE(parse_server_message("(see 1 ((f c) 1 2)"));
  EXPECT_FALSE(parse_server_message(""));
  EXPECT_FALSE(parse_server_message("(think)(think)"));
  EXPECT_FALSE(parse_player_commands("done"));
  EXPECT_FALSE(parse_player_commands(std::string(9000, '(')));
  std::string binary;
  for (int k = 0; k < 4096; ++k) binary += static_cast<char>((k * 131 + 7) % 256);
  EXPECT_FALSE(parse_server_message(binary));
}

// Inputs the fuzzer found: each once parsed but serialized to something that did not parse again.
TEST(Errors, FuzzerFindingsAreRefused) {
  // A fullstate must have the six sections rcssserver always writes.
  EXPECT_EQ(parse_server_message("(fullstate 0 )").error().message,
            "expected (pmode ...) in the fullstate at offset 13, got end of list");
  EXPECT_FALSE(parse_server_message(
      "(fullstate 0 (pmode play_on) (vmode high normal) (count) (score 0 0) ((b) 0 0 0 0))"));
  // A team name is an atom; a quoted string is not a team name.
  EXPECT_FALSE(parse_player_commands("(reconnect \"0 (Qode(0306gh \" 3)"));
  EXPECT_FALSE(parse_player_commands("(init \"A B\" (version 18))"));
  EXPECT_FALSE(parse_coach_commands("(init \"A B\" (version 18))", CoachKind::Online));
  EXPECT_TRUE(parse_player_commands("(reconnect HELIOS_B 3)"));
}

TEST(Truncation, EveryPrefixOfRealMessagesIsRefusedOrParsed) {
  // Every prefix of a real see / sense_body / fullstate either fails cleanly or parses.
  int n = 0;
  const std::string see =
      "(see 0 ((f c) 49.4 48) ((f c t) 33.1 5 0 0) ((b) 3.3 12 0 0) ((p \"HELIOS_B\" 3) 10.2 -5 0 0 180 170 "
      "k) ((l r) 36.1 -86))";
  const std::string sb =
      "(sense_body 0 (view_mode high normal) (stamina 8000 1 130600) (speed 0 0) (head_angle 0) (kick 0) "
      "(dash 0) (turn 0) "
      "(say 0) (turn_neck 0) (catch 0) (move 0) (change_view 0) (change_focus 0) (arm (movable 0) (expires "
      "0) (target 0 0) "
      "(count 0)) (focus (target none) (count 0)) (tackle (expires 0) (count 0)) (collision none) (foul "
      "(charged 0) (card "
      "none)) (focus_point 0 0))";
  for (const std::string* s : {&see, &sb}) {
    for (std::size_t k = 0; k < s->size(); ++k) {
      auto m = parse_server_message(std::string_view(*s).substr(0, k));
      EXPECT_FALSE(m) << k;
      ++n;
    }
    EXPECT_TRUE(parse_server_message(*s));
  }
  std::printf("truncated prefixes refused: %d\n", n);
}

}  // namespace
}  // namespace unison::protocol
