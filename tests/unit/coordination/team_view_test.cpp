// The own team view built from a world model fed with the server's own sensor messages
// (server::Match stepped by core/sim, observed through server/sensors.hpp).

#include <gtest/gtest.h>

#include "unison/base/rng.hpp"
#include "unison/coordination/team_view.hpp"
#include "unison/server/match.hpp"
#include "unison/server/sensors.hpp"
#include "unison/worldmodel/say_codec.hpp"
#include "unison/worldmodel/world_model.hpp"

namespace unison::coordination {
namespace {

TEST(TeamView, ATeammateSeenTacklingIsFrozenOnlyWhileTheSightingIsFresh) {
  // 7 sees 8 tackle, then turns away and only hears 8's says (each renews 8's track to age 1).
  // 8 is frozen in 7's view for the 2 cycles after the sighting, not for as long as 8 talks: the
  // old marker made a talking teammate's claims count for nothing (game 1 of seeds 1-16: 8
  // tackled, was heard for 20 cycles, and 11 ran beside its claimed chase for 2 cycles).
  SeededRng rng(7);
  server::Match m(ServerParams{}, rng);
  m.change_mode(PlayMode::PlayOn);
  m.team(Side::Left).name = "Unison";
  const PlayerId me{Side::Left, 7}, tackler{Side::Left, 8};
  m.add_player(me, false);
  m.add_player(tackler, false);  // (after this, a reference from the first add would dangle)
  m.player(me)->pos = {0.0, 0.0};
  m.player(tackler)->pos = {8.0, 0.0};
  m.ball().pos = {8.6, 0.0};
  server::SensorState s;
  s.version = 18;
  s.synch_see = true;
  WorldModelConfig cfg;
  cfg.protocol_version = 18;
  WorldModel wm(cfg);
  wm.set_team_name("Unison");
  wm.set_identity(Side::Left, 7, false);
  protocol::Hear play_on;
  play_on.message = "play_on";
  play_on.quoted = false;
  wm.on_hear(play_on);
  ASSERT_TRUE(m.apply_command(tackler, BodyCommand{Tackle{0.0, false}}).taken);
  m.step();
  wm.on_sense_body(server::make_sense_body(m, *m.player(me), s));
  wm.on_see(server::make_see(m, *m.player(me), s, rng));
  const ViewMemory mem{};
  const auto frozen_8 = [&] {
    const TeamView v = build_own_view(wm, mem, ViewParams{});
    const Mate* x = v.mate(8);
    return x && x->frozen;
  };
  EXPECT_TRUE(frozen_8()) << "seen tackling this cycle";
  // Now 7 looks away (no see) and hears 8 every cycle.
  for (int c = 1; c <= 4; ++c) {
    m.step();
    wm.on_sense_body(server::make_sense_body(m, *m.player(me), s));
    protocol::Hear h;
    h.time = m.time();
    h.from = protocol::Hear::From::Teammate;
    h.unum = 8;
    h.dir = 0.0;
    h.message = encode_say(TeamSay{m.player(tackler)->pos, std::nullopt, std::nullopt, false});
    wm.on_hear(h);
    if (c <= 2)
      EXPECT_TRUE(frozen_8()) << c << " cycles after the sighting";
    else
      EXPECT_FALSE(frozen_8()) << c << " cycles after the sighting, heard this cycle";
  }
}

}  // namespace
}  // namespace unison::coordination
