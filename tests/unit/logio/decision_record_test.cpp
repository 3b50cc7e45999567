// The decision log's record: what the writer writes the reader reads back as the same record, a
// real line of our player is written back byte for byte, and malformed lines are errors that say
// what is wrong.
#include "unison/logio/decision_record.hpp"

#include <gtest/gtest.h>

#include <random>
#include <string>
#include <vector>

#include "test_util.hpp"

namespace unison::logio {
namespace {

/// A line unison-player wrote (the real transcript of tests/unit/agent_app replayed, HELIOS_A-11.jsonl
/// t 323; its 12 players cut to 3), with every field it writes, in its order.
const std::string kRealLine =
    R"j({"t":323,"mode":"play_on","side":"l","unum":11,"version":18,"self":{"x":4.031,"y":-8.703,)j"
    R"j("vx":0.256,"vy":-0.047,"body":-9.47,"neck":65,"stamina":6501.79,"effort":0.984,"sigma":0.091,)j"
    R"j("fix":323},"ball":{"x":4.597,"y":-15.298,"vx":0.589,"vy":-0.077,"age":1,"vel_age":1,)j"
    R"j("sigma":0.127,"vsigma":0.029,"heard_age":1000,"from_heard":false},"players":[{"side":"l",)j"
    R"j("goalie":false,"x":3.963,"y":21.629,"age":4,"unum":10},{"side":"r","goalie":false,"x":47.226,)j"
    R"j("y":-0.447,"age":8,"unum":null},{"side":"r","goalie":false,"x":3.134,"y":-8.774,"age":0,)j"
    R"j("unum":6}],"strategy":"default","comm":true,"action":"formation","task":"gohome",)j"
    R"j("partner":null,"target":[12.758,-5.309],"receiver":null,"reach":{"me":null,"mate":5,"opp":6},)j"
    R"j("assignment":null,"stuck":false,"dead":[],"commands":"(turn 76.2528)(turn_neck -155)(done)"})j";

/// Random records whose reals are multiples of 0.001 (what the writer's 3 decimals keep).
class RandomRecords {
 public:
  explicit RandomRecords(unsigned seed) : rng_(seed) {}

  DecisionRecord next() {
    DecisionRecord r;
    r.t = integer(0, 1000000);
    r.mode = maybe(static_cast<PlayMode>(integer(1, static_cast<int>(PlayMode::MAX) - 1)));
    r.side = coin() ? Side::Left : Side::Right;
    r.unum = integer(1, kMaxPlayers);
    r.version = maybe(integer(15, 19));
    if (coin(0.9))
      r.self = SelfRecord{real(), real(), real(), real(), real(),
                          real(), real(), real(), real(), integer(-1, 6000)};
    if (coin(0.8))
      r.ball = BallRecord{real(),           real(), real(), real(),           integer(0, 1000),
                          integer(0, 1000), real(), real(), integer(0, 1000), coin()};
    for (int i = integer(0, 21); i > 0; --i)
      r.players.push_back({pick({Side::Left, Side::Right, Side::Neutral}), coin(0.1), real(), real(),
                           integer(0, 100), maybe(integer(1, kMaxPlayers))});
    r.strategy = text();
    r.comm = maybe(coin());
    r.action = text();
    r.task = maybe(task());
    r.partner = maybe(integer(1, kMaxPlayers));
    r.target = maybe(Vec2{real(), real()});
    r.receiver = maybe(integer(1, kMaxPlayers));
    r.reach = {maybe(integer(0, 100)), maybe(integer(0, 100)), maybe(integer(0, 100))};
    if (coin()) {
      r.assignment.emplace();
      for (int i = integer(0, 11); i > 0; --i)
        r.assignment->push_back({integer(1, kMaxPlayers), maybe(task()), maybe(integer(1, kMaxPlayers)),
                                 maybe(real()), maybe(Vec2{real(), real()})});
      r.rule = text();  // written only with an assignment
    }
    r.stuck = maybe(coin());
    for (int i = integer(0, 3); i > 0; --i) r.dead.push_back(integer(1, kMaxPlayers));
    r.commands = text();
    return r;
  }

 private:
  int integer(int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(rng_); }
  bool coin(double p = 0.5) { return std::bernoulli_distribution(p)(rng_); }
  double real() { return integer(-120000, 120000) / 1000.0; }
  Task task() { return static_cast<Task>(integer(0, static_cast<int>(Task::SetPlay))); }
  template <typename T>
  std::optional<T> maybe(T v) {
    return coin(0.7) ? std::optional<T>(v) : std::nullopt;
  }
  template <typename T>
  T pick(std::initializer_list<T> values) {
    return *(values.begin() + integer(0, static_cast<int>(values.size()) - 1));
  }
  /// ASCII with the characters JSON escapes (quotes, backslashes, control characters).
  std::string text() {
    std::string s;
    for (int i = integer(0, 40); i > 0; --i)
      s += coin(0.1) ? pick({'"', '\\', '\n', '\t', '\x01', '\x1f'}) : static_cast<char>(integer(0x20, 0x7e));
    return s;
  }
  std::mt19937 rng_;
};

TEST(DecisionRecord, WrittenRecordsReadBackEqual) {
  RandomRecords gen(20240528);
  for (int i = 0; i < 2000; ++i) {
    const DecisionRecord r = gen.next();
    const std::string line = to_json_line(r);
    const auto back = parse_decision_record(line);
    ASSERT_TRUE(back) << back.error().to_string() << "\n" << line;
    ASSERT_EQ(*back, r) << line;
    ASSERT_EQ(to_json_line(*back), line);
  }
}

TEST(DecisionRecord, ARealLineIsWrittenBackByteForByte) {
  const auto r = parse_decision_record(kRealLine);
  ASSERT_TRUE(r) << r.error().to_string();
  EXPECT_EQ(r->t, 323);
  EXPECT_EQ(r->mode, PlayMode::PlayOn);
  EXPECT_EQ(r->task, Task::GoHome);
  ASSERT_EQ(r->players.size(), 3u);
  EXPECT_EQ(r->players[1].unum, std::nullopt);
  EXPECT_EQ(r->target, (Vec2{12.758, -5.309}));
  EXPECT_EQ(r->reach.mate, 5);
  EXPECT_FALSE(r->assignment);
  EXPECT_EQ(to_json_line(*r), kRealLine);
}

TEST(DecisionRecord, OptionsSkipTheWorldAndTheDetails) {
  const auto r = parse_decision_record(kRealLine, {.world = false, .details = false});
  ASSERT_TRUE(r) << r.error().to_string();
  EXPECT_FALSE(r->self);
  EXPECT_FALSE(r->ball);
  EXPECT_TRUE(r->players.empty());
  EXPECT_FALSE(r->target);
  EXPECT_EQ(r->reach, ReachRecord{});
  EXPECT_EQ(r->commands, "");
  EXPECT_EQ(r->action, "formation");  // the rest is read
}

TEST(DecisionRecord, OlderAndNewerPlayersRecordsRead) {
  // An older player's minimal record: every other field takes its default.
  const auto old = parse_decision_record(R"({"t":1,"side":"l","unum":1})");
  ASSERT_TRUE(old) << old.error().to_string();
  EXPECT_EQ(old->task, std::nullopt);
  EXPECT_EQ(old->stuck, std::nullopt);
  // A ball without vel_age has it equal to age; a task this reader does not know is no task.
  const auto newer = parse_decision_record(
      R"({"t":2,"side":"r","unum":3,"task":"juggle","ball":{"x":1,"y":2,"vx":0,"vy":0,"age":4}})");
  ASSERT_TRUE(newer) << newer.error().to_string();
  EXPECT_EQ(newer->task, std::nullopt);
  ASSERT_TRUE(newer->ball);
  EXPECT_EQ(newer->ball->vel_age, 4);
}

TEST(DecisionRecord, MalformedLinesNameWhatIsWrong) {
  const auto error = [](std::string_view line) {
    const auto r = parse_decision_record(line);
    return r ? std::string("(parsed)") : r.error().message;
  };
  EXPECT_EQ(error(R"({"t":"seven","side":"l","unum":5})"), "no integer field 't'");
  EXPECT_EQ(error(R"({"t":-1,"side":"l","unum":5})"), "field 't' out of range 0..1000000");
  EXPECT_EQ(error(R"({"t":1,"side":"x","unum":1})"), "field 'side' must be \"l\" or \"r\"");
  EXPECT_EQ(error(R"({"t":1,"side":"l","unum":12})"), "field 'unum' must be an integer 1..11");
  EXPECT_EQ(error(R"({"t":1,"side":"l","unum":1,"stuck":"yes"})"), "field 'stuck' is not a boolean");
  EXPECT_EQ(error(R"({"t":1,"side":"l","unum":1,"partner":1.5})"), "field 'partner' is not an integer");
  EXPECT_EQ(error(R"({"t":1,"side":"l","unum":1,"task":7})"), "field 'task' is not a string");
  EXPECT_EQ(error(R"({"t":1,"side":"l","unum":1,"self":{"y":0,"vx":0,"vy":0,"body":0}})"),
            "field 'self.x' is missing or not a number");
  EXPECT_EQ(error(R"({"t":1,"side":"l","unum":1,"target":[1]})"), "field 'target' is not [x, y]");
  EXPECT_EQ(error(R"({"t":1,"side":"l","unum":1,"assignment":[{"task":"go2ball"}]})"),
            "an 'assignment' entry has no 'unum'");
  EXPECT_EQ(error("[1,2]"), "not a JSON object");
  // A line cut while being written: nlohmann names the column.
  EXPECT_EQ(error(kRealLine.substr(0, 100)),
            "not a JSON object: parse error at line 1, column 101: syntax error while parsing object key - "
            "unexpected end of input; expected string literal");
}

TEST(DecisionLogWriter, WritesTheLinesPlainOrGzip) {
  RandomRecords gen(7);
  std::vector<DecisionRecord> records;
  std::string expected;
  for (int i = 0; i < 300; ++i) {  // more than one 64 KiB batch
    records.push_back(gen.next());
    expected += to_json_line(records.back()) + '\n';
  }
  for (const Compression c : {Compression::None, Compression::Gzip}) {
    const std::string path =
        (test::temp_dir() / (c == Compression::Gzip ? "d.jsonl.gz" : "d.jsonl")).string();
    {
      auto w = DecisionLogWriter::open(path, c);
      ASSERT_TRUE(w) << w.error().to_string();
      for (const auto& r : records) w->write(r);
      EXPECT_EQ(w->records(), 300);
    }
    auto in = LineReader::open(path);
    ASSERT_TRUE(in);
    EXPECT_EQ(in->compression(), c);
    std::string text;
    std::size_t n = 0;
    while (auto line = in->next()) {
      const auto r = parse_decision_record(*line);
      ASSERT_TRUE(r) << path << ":" << in->line_number() << ": " << r.error().message;
      EXPECT_EQ(*r, records[n++]);
      text.append(*line).push_back('\n');
    }
    EXPECT_EQ(n, records.size());
    EXPECT_EQ(text, expected);
    if (c == Compression::None) {
      EXPECT_EQ(test::read_bytes(path), expected);
    }
  }
}

TEST(DecisionLogWriter, OpenErrorNamesThePath) {
  const auto w = DecisionLogWriter::open("/nonexistent-dir/x.jsonl");
  ASSERT_FALSE(w);
  EXPECT_NE(w.error().to_string().find("/nonexistent-dir/x.jsonl"), std::string::npos);
}

}  // namespace
}  // namespace unison::logio
