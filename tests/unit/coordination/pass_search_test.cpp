// The pass search (best_pass): open lanes, and the silent passer's margin and slack.
#include <gtest/gtest.h>

#include "helpers.hpp"
#include "unison/coordination/pass_search.hpp"

namespace unison::coordination {
namespace {

using test::entry;
using test::mate;
using test::team;
using test::view;

/// 7 holds the ball at the centre; 10 and 11 ahead on either side, `gap` metres of own-frame x
/// apart (11 the farther forward).
TeamView two_receivers(Unum viewer, double gap, bool hearing) {
  std::vector<Mate> t{mate(1, {-50.0, 0.0}, 0.0, true), mate(7, {0.0, 0.0}), mate(10, {12.0, -8.0}, 180.0),
                      mate(11, {12.0 + gap, 8.0}, 180.0)};
  auto v = view(viewer, t, {0.4, 0.0}, {}, {{30.0, 25.0}});
  v.hearing = hearing;
  return v;
}

class PassSearch : public ::testing::Test {
 protected:
  test::Env env;
  CoordParams p;
};

TEST_F(PassSearch, BlockedLaneIsNotAPassTarget) {
  auto t = team();
  t[6].state.pos = {0.0, 0.0};
  t[10].state.pos = {15.0, 0.0};
  // Opponents on the line to 11 and close to every other forward teammate.
  const auto v = view(7, t, {0.4, 0.0}, {}, {{7.0, 0.2}});
  const auto m = env.model();
  const auto pc = best_pass(v, v.mates[6], m, p);
  if (pc) {
    EXPECT_NE(pc->receiver, 11);
  }
  const auto a = assign_team(v, m, test::formations(), p);
  if (entry(a, 7).task == Task::Pass2Player) {
    EXPECT_NE(entry(a, 7).partner, Unum{11});
  }
}

TEST_F(PassSearch, SilentPasserPassesOnlyToAClearlyBestReceiver) {
  const auto m = env.model();
  p.pass_silent_margin = 2.5;  // the rule as tried (off by default)
  p.pass_silent_slack = 0.8;
  int checked = 0;
  // Nearly tied candidates: without hearing 7 does not pass (two views could pick either) ...
  const auto tied = two_receivers(7, 0.5, false);
  EXPECT_FALSE(best_pass(tied, *tied.mate(7), m, p));
  EXPECT_NE(entry(assign_team(tied, m, test::formations(), p), 7).task, Task::Pass2Player);
  // ... while a receiver that hears the said receiver makes the same choice acceptable.
  const auto heard = two_receivers(7, 0.5, true);
  const auto ph = best_pass(heard, *heard.mate(7), m, p);
  ASSERT_TRUE(ph);
  EXPECT_EQ(ph->receiver, 11);
  checked += 3;
  // A clear best is passed to silently, and every other view predicts the same receiver.
  const auto clear = two_receivers(7, 4.0, false);
  const auto pc = best_pass(clear, *clear.mate(7), m, p);
  ASSERT_TRUE(pc);
  EXPECT_EQ(pc->receiver, 11);
  for (Unum viewer : {Unum{1}, Unum{10}, Unum{11}}) {
    const auto v = two_receivers(viewer, 4.0, false);
    const auto a = assign_team(v, m, test::formations(), p);
    EXPECT_EQ(entry(a, 7).task, Task::Pass2Player) << viewer;
    EXPECT_EQ(entry(a, 7).partner, Unum{11}) << viewer;
    EXPECT_EQ(entry(a, 11).task, Task::ReceivePass) << viewer;
    ++checked;
  }
  // The other views predict the passer's best candidate without the margin (it may see a clear
  // choice where they see a near tie): 11 expects the tied pass too.
  const auto tied11 = two_receivers(11, 0.5, false);
  const auto p11 = best_pass(tied11, *tied11.mate(7), m, p);
  ASSERT_TRUE(p11);
  EXPECT_EQ(p11->receiver, 11);
  ++checked;
  std::printf("%d silent-pass checks\n", checked);
}

TEST_F(PassSearch, SilentPasserKeepsASlackOnTheReceiverTests) {
  const auto m = env.model();
  p.pass_silent_margin = 2.5;  // the rule as tried (off by default)
  p.pass_silent_slack = 0.8;
  // 11 alone ahead, an opponent just beyond receiver_free (by less than the slack): a heard pass
  // goes to 11, a silent one does not (another view may see the opponent within receiver_free).
  std::vector<Mate> t{mate(1, {-50.0, 0.0}, 0.0, true), mate(7, {0.0, 0.0}), mate(11, {15.0, 5.0}, 180.0)};
  const Vec2 opp{15.0 + p.receiver_free + 0.5 * p.pass_silent_slack, 5.0};  // behind it, off the lane
  auto v = view(7, t, {0.4, 0.0}, {}, {opp});
  v.hearing = true;
  const auto ph = best_pass(v, *v.mate(7), m, p);
  ASSERT_TRUE(ph);
  EXPECT_EQ(ph->receiver, 11);
  v.hearing = false;
  EXPECT_FALSE(best_pass(v, *v.mate(7), m, p));
  // With the opponent farther than the slack, the silent pass is played.
  auto far = view(7, t, {0.4, 0.0}, {}, {{15.0 + p.receiver_free + 2.0 * p.pass_silent_slack, 5.0}});
  const auto pf = best_pass(far, *far.mate(7), m, p);
  ASSERT_TRUE(pf);
  EXPECT_EQ(pf->receiver, 11);
}

}  // namespace
}  // namespace unison::coordination
