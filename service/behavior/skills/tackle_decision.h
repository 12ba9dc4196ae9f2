// TackleDecision: whether to tackle this cycle, and in which direction.
//
// A tackle freezes the tackler for tackle_cycles (10), so it is worth it
// only when an opponent has the ball (kickable for it now) or will get it
// before any of us, and the success probability
// (TackleSuccessProbability, S:src/player.cpp Player::tackle) clears a
// threshold -- a lower one near our goal, where losing the duel costs a
// shot. The direction (relative to the body) maximises the ball's
// resulting velocity toward the opponent goal (TackleAccel; backward
// tackles have no power with max_back_tackle_power 0). No foul tackles.
// Pure function; thread-safe.
#ifndef SS2D_SERVICE_BEHAVIOR_SKILLS_TACKLE_DECISION_H_
#define SS2D_SERVICE_BEHAVIOR_SKILLS_TACKLE_DECISION_H_

#include <optional>

#include "service/action/player_commands.h"
#include "service/behavior/skills/decision_context.h"

namespace ss2d {

struct TackleOptions {
  // Least success probability to tackle (HB Bhv_BasicTackle uses 0.8 in
  // general, lower in danger).
  // (0.8 / 0.6 let helios dribble past our defenders in the first
  // matches.)
  double min_probability = 0.7;
  // Near our goal (ball x below danger_x) accept this. Session 4 set 0.35
  // (a failed tackle there seemed to cost little more than the shot);
  // session 35 measured 0.6 against it over 40 matches a side: -0.85 +-
  // 0.23 a match against -1.50 +- 0.25, the goals within 40 cycles of a
  // tackle in our box 41 -> 24 (docs/TEAM.md, "Session 35").
  double min_probability_danger = 0.6;
  double danger_x = -30.0;
  // Tackle when the opponent reaches the ball this many cycles before us.
  int opponent_lead = 1;
  // Direction search step (degrees).
  double dir_step = 10.0;
  // > 0: score each direction also by who reaches the tackled ball first
  // (InterceptEstimator for every player seen, self frozen tackle_cycles):
  // this weight times (their cycles - our cycles), clipped to
  // +-reach_cap_cycles, is added to the ball-speed score (m/cycle). Our
  // tackles in our third went to them in 80-95 % of cases. 0: off.
  double reach_weight = 0.0;
  int reach_cap_cycles = 5;
  // min_probability_danger holds only while the ball is this central
  // (|y| below it, metres); wider, below danger_x too, min_probability.
  // A failed tackle freezes the tackler for 10 cycles: at the touch line
  // their winger then runs into our by-line corner unopposed (session 25:
  // 13-23 such dribbles a 10-match run, a quarter of the goals against
  // within 60 cycles of one). Session 26 (rules_tackle_wide, 20): 8-30
  // in 10 matches, as many of those dribbles. Beyond the pitch = off.
  double danger_max_abs_y = 1000.0;
};

std::optional<TackleCmd> DecideTackle(const DecisionContext& ctx,
                                      const TackleOptions& options = {});

}  // namespace ss2d

#endif  // SS2D_SERVICE_BEHAVIOR_SKILLS_TACKLE_DECISION_H_
