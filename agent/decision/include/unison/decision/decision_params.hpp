#pragma once
// The decision layer's thresholds: every number the strategies decide by, with its unit and why.
// Server and player-type parameters are not here: they come from the world model's ServerParams
// and PlayerType.

#include "unison/skills/skills.hpp"

namespace unison {

struct DecisionParams {
  skills::SkillParams skills{};

  // --- ages: how old a belief may be and still count
  int track_max_age = 20;      ///< [cycles] players seen longer ago are left out of the reach race, the
                               ///  set-play kicker choice and the closest-teammate test
  int teammate_max_age = 12;   ///< [cycles] teammates seen longer ago are not pass targets
  int opponent_max_age = 10;   ///< [cycles] with the ball: opponents seen longer ago are ignored (lanes,
                               ///  cone, the threat held off, the opponent goalie)
  int catch_ball_max_age = 1;  ///< [cycles] Default/Paper goalie: catch only a ball seen this recently
  int tackle_opp_max_age = 1;  ///< [cycles] Paper: an opponent at the ball seen this recently is tackled
  int press_max_age = 2;       ///< [cycles] Paper: an opponent seen this recently may press the passer
  int nearby_max_age = 3;      ///< [cycles] players seen this recently may kick next step (view) or
                               ///  block us (get_unstuck)
  int ball_look_max_age = 4;   ///< [cycles] look at the ball when its info is this fresh, else scan

  // --- who gets to the ball
  int reach_horizon = 60;           ///< [cycles] closed-form reach estimates look this far ahead
  double reach_extra_cycles = 1.0;  ///< [cycles] a player reaches a ball point when its running cycles plus
                                    ///  this (a turn) are at most the ball's
  int intercept_margin = 0;         ///< [cycles] chase when my reach <= best teammate's reach + margin
  double opp_control_margin = 2.0;  ///< [cycles] a side controls the ball when its reach is this much better
  double chase_tolerance = 0.5;     ///< [m] go_to_point tolerance chasing a ball without an intercept plan
  double tackle_opp_ball_dist = 1.2;  ///< [m] Paper: an opponent this close to the ball is tackled
  double search_turn = 60.0;          ///< [deg] turn moment while the ball is unknown

  // --- with the ball (Default, Solo)
  double shoot_dist = 20.0;             ///< [m] shoot when the opponent goal centre is closer than this
  double kick_forward_aim_dist = 30.0;  ///< [m] Solo: closer to the goal, kick forward at shoot_target, else
                                        ///  at the goal centre
  double dribble_space = 6.0;           ///< [m] dribble when no opponent is this close in the forward cone
  double dribble_cone = 50.0;           ///< [deg] half-angle of that cone
  double dribble_step = 10.0;           ///< [m] a free dribble aims this far ahead (own frame)
  double dribble_y_shrink = 0.9;        ///< [1] ... with y scaled by this (drifts towards the middle)
  double dribble_y_max = 28.0;          ///< [m] ... and |y| at most this
  double dribble_field_margin = 2.0;    ///< [m] ... and this far inside the lines
  double pass_min = 4.0;                ///< [m] shortest pass
  double pass_max = 35.0;               ///< [m] longest pass
  double lane_width = 2.5;              ///< [m] an opponent this close to the pass line blocks it ...
  double lane_growth = 0.1;             ///< [m/m] ... plus this per metre along the line
  double lane_beyond = 2.0;             ///< [m] ... up to this far beyond the receiver
  double pass_length_weight = 0.2;      ///< [m/m] pass score: the receiver's own-frame x minus this per metre
  double pass_back_max = 10.0;          ///< [m] pass only when the best score is above my own x minus this
  double clear_x = -25.0;               ///< [m, own frame] clear the ball behind this x (or in our set play)
  double hold_threat_dist = 3.0;        ///< [m] shield the ball from the nearest opponent this close
  double pass_commit_free = 2.0;        ///< [m] paper: a passer with no opponent this close holds the ball
                                        ///  one cycle and says its receiver before the kick (the receiver
                                        ///  decides receive_pass in the kick cycle). An unsaid pass matched
                                        ///  ~53%, a said one 99%: 3 m (kicking at once with an opponent at
                                        ///  2-3 m) gave pass-match 81.2%, 2 m 89.9% (48 games each), one on
                                        ///  the ball 98.69 / 98.64%, paired -0.05 +- 0.11 (within noise)

  // --- positioning
  double home_tolerance = 1.5;     ///< [m] close enough to the formation home
  double home_far = 6.0;           ///< [m] farther from home than this: full power (server maxpower),
                                   ///  else dash_power_near
  double dash_power_near = 70.0;   ///< [power] to a near home (saves stamina for the last metres)
  double dash_power_tired = 50.0;  ///< [power] to a home or target state below low_stamina
  double low_stamina = 3500.0;     ///< [stamina] below this, return to formation at reduced power
  double target_tolerance = 0.5;   ///< [m] Paper, tired: go_to_pose position tolerance of a target state
  double target_angle_tolerance = 10.0;  ///< [deg] ... and its body-angle tolerance
  double goalie_tolerance = 0.5;         ///< [m] the goalie's go_to_point tolerance to its guard position
  double move_tolerance = 0.6;           ///< [m] before kick-off: (move) again when farther from home
  double face_centre_angle = 15.0;       ///< [deg] before kick-off: turn to the centre spot when farther off
  double face_ball_angle = 30.0;       ///< [deg] at home or a target state: turn to the ball when farther off
  double face_ball_idle_angle = 20.0;  ///< [deg] in their set play and when idle (Paper wait): the same
  double face_ball_goalie_angle = 15.0;  ///< [deg] the goalie at its guard position: the same
  double face_goal_angle = 10.0;         ///< [deg] our set-play kicker waiting: turn to the opponent goal
  double setplay_clear_margin = 0.5;     ///< [m] in opponent set plays keep the 9.15 m circle
                                         ///  (ServerParams::kCenterCircleR) plus this from the ball
  double setplay_overhang = 3.0;         ///< [m] ... where a position may lie this far outside the lines
  int setplay_wait = 15;                 ///< [cycles] our set-play kicker waits this long for the others
  double kicker_approach = 0.5;  ///< [share of kickable area] our set-play kicker's go_to_point tolerance

  // --- Paper: get_unstuck
  double unstuck_dir_step = 45.0;  ///< [deg] that dash's direction, rounded to this step

  // --- neck, view and say
  double kick_soon_run = 1.0;    ///< [m] a player may kick next step within kickable reach + this run
  double neck_min_moment = 0.5;  ///< [deg] smaller neck turns are not sent
  int say_ball_max_age = 1;      ///< [cycles] Paper: say the ball when seen (not heard) this recently
  double say_ball_dist = 20.0;   ///< [m] say the ball only when it was seen this cycle closer than this
                                 ///  (and this player believes it is the closest teammate to it)
};

}  // namespace unison
