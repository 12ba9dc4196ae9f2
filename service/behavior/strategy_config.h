// StrategyConfig: every tunable of the team in one value -- the physics
// models' options, the skills' options, the team parts (formation, set
// plays, goalie, support, marking), the rule-based planner, the chain
// planner's config and the per-decision budget. Built once per team and
// passed by const& to MakeStrategy; each field's defaults and provenance
// are in its Options struct.
#ifndef SS2D_SERVICE_BEHAVIOR_STRATEGY_CONFIG_H_
#define SS2D_SERVICE_BEHAVIOR_STRATEGY_CONFIG_H_

#include <memory>

#include "service/behavior/skills/dribble_executor.h"
#include "service/behavior/skills/focus_policy.h"
#include "service/behavior/skills/go_to_point.h"
#include "service/behavior/skills/hold_ball.h"
#include "service/behavior/skills/kick_executor.h"
#include "service/behavior/skills/look_first.h"
#include "service/behavior/skills/say_policy.h"
#include "service/behavior/skills/skill_models.h"
#include "service/behavior/skills/stamina_policy.h"
#include "service/behavior/skills/tackle_decision.h"
#include "service/behavior/skills/view_control.h"
#include "service/behavior/team/defensive_assigner.h"
#include "service/behavior/team/dynamic_formation.h"
#include "service/behavior/team/goalie.h"
#include "service/behavior/team/off_ball_movement.h"
#include "service/behavior/team/press_policy.h"
#include "service/behavior/team/rule_based_planner.h"
#include "service/behavior/team/set_play.h"

namespace ss2d {
namespace chain {
struct ChainConfig;
}  // namespace chain

struct StrategyConfig {
  SkillModelOptions models;
  DynamicFormationOptions formation;
  StaminaOptions stamina;
  KickExecutorOptions kick;
  DribbleExecutorOptions dribble;
  HoldBallOptions hold;
  // The holder's look at the stale opponents before deciding
  // (skills/look_first.h).
  LookFirstOptions look_first;
  TackleOptions tackle;
  ViewOptions view;
  SayOptions say;
  // v18 focus point on the ball (skills/focus_policy.h).
  FocusOptions focus;
  GoalieOptions goalie;
  SetPlayOptions set_play;
  SupportOptions support;
  ProximityAssignerOptions marking;
  PressOptions press;
  RuleBasedPlannerOptions rules;
  // The chain planner's config (service/chain); null = its defaults.
  std::shared_ptr<const chain::ChainConfig> chain;

  // Positioning run: arrival radius (metres).
  double position_dist_thr = 1.0;
  // Arrival radius at the PressPolicy block spot (metres).
  double block_dist_thr = 0.5;
  // A player farther than this from the ball recovers stamina (metres).
  double far_from_play_dist = 35.0;
  // A player within this many cycles of our fastest chases too when the
  // ball is contested (one chaser let helios dribble through).
  int chase_tolerance = 1;
  // Who chases: teammates' intercept cycles count this much more per
  // cycle since they were seen (under perception a stale teammate that
  // looked nearer left the ball to nobody).
  double teammate_staleness_factor = 0.5;
  // A second player chases (intercepts) the ball they control when it is
  // below this x (inside our penalty area); elsewhere in our half the
  // second of us blocks the dribble lane instead (PressPolicy). (-20 sent
  // two chasers after the ball and left the lane open.)
  double press_x = -36.0;
  // Wall-clock budget of one on-ball search (ms); the decision's own
  // deadline is respected too. The brain's decision deadline is ~60 ms
  // in synch mode (synch_offset); 20 ms leaves room for 11 players on 2
  // cores.
  double chain_budget_ms = 20.0;
  // Moves before kick-off: re-move when farther than this from the spot.
  double move_tolerance = 0.5;
  // Ball search: when the ball has not been seen for this many cycles the
  // estimate is no longer worth looking at (in a real match against
  // helios-base, half of all decisions had the ball unseen for 20+ cycles
  // while the players kept looking where they believed it was), so the
  // player turns its body to sweep the field until it sees the ball again.
  // With normal view a tracked ball is seen every 2nd cycle (pos_count 0/1).
  int ball_search_after = 6;
  // Face rotation per cycle while searching (degrees): about a narrow view
  // cone per cycle, two per normal-view see.
  double ball_search_turn = 60.0;
  // One marking assignment per team and cycle: the first player of the
  // team that marks in a cycle computes the assignment from its world and
  // publishes it to the team's shared state (team/team_decisions.h); its
  // teammates in that cycle stand where it says instead of computing their
  // own. Needs the brain's team state (one brain serving the whole team);
  // without it, or off, every player assigns from its own world.
  bool shared_marking = false;
  // A teammate announced a pass to this player (say codec kPass) at most
  // this many cycles ago: it intercepts whoever its own world says is
  // fastest (the kicker knew the pass was for it). 0: off.
  int receiver_chase_cycles = 0;
  // Positioning (formation, marks, support, blocks) dashes obliquely
  // within this distance when the direction's dash rate is at least
  // position_omni_min_rate (GoToPointOptions::wide_omni_dash_dist). 0: off.
  double position_omni_dash_dist = 0.0;
  double position_omni_min_rate = 0.7;
  // A player who reaches the free ball within this many cycles chases it
  // whoever else is faster (helios-base Bhv_BasicMove: self_min <= 3), so a
  // loose ball near several of us gets more than one. 0: off.
  int chase_near_cycles = 0;
  // InterceptSkillOptions::small_turn_dash_angle for the intercept runs
  // (degrees). 0: off.
  double intercept_small_turn_dash_angle = 0.0;
  // The chain planner: when its best chain holds the ball with an opponent
  // within this (metres) of it, the rules decide instead (a clear, a pass
  // or a dribble; a pressed hold was stolen 11 times in one chain_stay
  // match). 0: off: at 3 with chain_stay's chain (session 12,
  // chain_stay_clear), 3 matches conceded 7.33 and kept the ball 7.6 kicks
  // a possession (chain_stay: 17.4).
  double chain_pressed_hold_dist = 0.0;
  // In defence, field players stand at the defensive assigner's mark spots
  // (`marking`: ProximityAssigner); false: at their formation homes, as
  // helios-base's players do (Bhv_BasicMove: intercept or the formation
  // point). Session 14: with our goalie and back four behind helios-base's
  // midfield and forwards, man marking conceded 6.75 a match over 4 and
  // the formation homes 4.50; the whole team, with the narrowed formation
  // and the midfield screen (DynamicFormationOptions), 2.62 a match over 8
  // against 3.88 with man marking (8, the same day). Off by default since
  // session 14.
  bool mark_in_defence = false;
  // The chain planner decides only with the ball at x >= this (metres,
  // our side attacks +x); behind it the rules do (their safe passes and
  // clears near our goal, the search for the attack). Far below the
  // pitch: the chain everywhere.
  double chain_min_x = -1000.0;
  // With mark_in_defence off: mark (zones first, then the opponents
  // nearest our goal: ProximityAssigner) only while the ball is wide near
  // our by-line (ProximityAssignerOptions::zone_ball_x / zone_ball_abs_y).
  // Session 19: in 22 of 26 goals against, one of helios-base's last
  // eight touches was there (20 at x < -44, |y| > 15: a winger at our
  // by-line corner, then a pass or dribble inside to a forward 5-15 m out
  // whom the formation homes left free).
  bool mark_at_by_line = false;
  // The second chaser of press_x only while the ball is within this of
  // the pitch's long axis (metres; 20.16: the penalty area's width). In
  // the goals of session 19 two of ours followed their winger along our
  // by-line while his pass went inside. Large: everywhere below press_x.
  double press_max_abs_y = 1000.0;
  // In play on (and at goal kicks), the formation homes, the back line and
  // the marking homes are taken from the ball where the first player of
  // either side (self included) will control it -- the ball's inertia
  // point at that step, at most this many cycles ahead -- instead of where
  // it is now, as helios-base's Strategy::updatePosition does (its step is
  // uncapped). On a long pass the team then moves toward the receiver
  // while the ball travels (session 24: our supporters ran 4-9 m behind
  // their homes in their third). 0: off, the ball now.
  int formation_reach_max_step = 0;
  // The fastest of us chases (intercepts) the ball only while self
  // reaches it less than chase_their_lead cycles after their fastest
  // player, or within chase_always_cycles; otherwise it keeps its
  // formation job (a block, a mark, the home). helios-base's
  // Bhv_BasicMove: self_min <= 3 or (self_min <= mate_min and self_min <
  // opp_min + 3). Session 25: in the 13 dribbles of 20-65 cycles from
  // midfield into our by-line corner of one 10-match run, our nearest
  // player intercepted in 124 of 148 sampled cycles, started goal-side
  // of the dribbler and ended 3-11 m behind him; at 3
  // (rules_chase_lead) such dribbles tripled and 10 matches conceded 37:
  // the chaser slows the winger even when beaten. Large: always chase
  // (the default).
  int chase_their_lead = 1000;
  int chase_always_cycles = 3;
};

}  // namespace ss2d

#endif  // SS2D_SERVICE_BEHAVIOR_STRATEGY_CONFIG_H_
