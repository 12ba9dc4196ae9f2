// PressPolicy: who of us presses an opponent on the ball, and how.
//
// While they control the ball or reach it first (their intercept cycles
// below ours), our field players (goalie excluded) are ranked by their own
// intercept cycles. The fastest chases (the strategy's interceptor). With
// their ball point x in [min_block_x, block_x] the second fastest blocks:
// it stands on the dribble lane between that point and the centre of our
// goal (wide, optionally down the line: block_wide_min_abs_y), block_dist
// from the ball, so the holder runs into it (and into a
// tackle). Nearer our goal the defenders mark instead (the strategy's
// press_x rule may send a second chaser there), except in the central
// shooting zone (shot_zone_abs_y), where the second fastest blocks the
// shot lane. Stateless; thread-safe.
#ifndef SS2D_SERVICE_BEHAVIOR_TEAM_PRESS_POLICY_H_
#define SS2D_SERVICE_BEHAVIOR_TEAM_PRESS_POLICY_H_

#include <optional>

#include "service/behavior/skills/decision_context.h"
#include "service/geom/vector2d.h"

namespace ss2d {

struct PressOptions {
  // The second presser blocks while the ball is below this x (our frame,
  // metres; 0 = our half). (One chaser let helios dribble through the
  // middle unopposed.)
  double block_x = 10.0;
  // ... and above this x: in and near our penalty area the defenders
  // mark instead (blocking there pulled a second defender to the by-line
  // and left the cut-back open: 0-19).
  double min_block_x = -34.0;
  // Block spot: this far from the opponent's ball point toward our goal
  // centre (metres).
  double block_dist = 2.5;
  // The blocker does not run farther than this to block (metres); beyond
  // it keeps its formation job.
  double max_block_run = 20.0;
  // Teammates' cycles count this much more per cycle since they were
  // seen (DecisionContext::TeammateCycles).
  double teammate_staleness_factor = 0.5;
  // Below min_block_x the second fastest still blocks while the ball point
  // is central (|y| below shot_zone_abs_y) and above shot_zone_min_x: it
  // stands in the shot lane. (In match 8, 12 of the 14 goals were shots
  // from x -36..-44 with |y| < 10 and our nearest player 3-9 m from the
  // shooter.) 0 = off.
  double shot_zone_abs_y = 0.0;
  double shot_zone_min_x = -47.0;
  // With their ball point wide (|y| >= block_wide_min_abs_y) the block
  // spot is block_dist toward (our goal line, ball y * block_wide_y_share)
  // instead of our goal centre: down the line, where their winger
  // dribbles. Session 21 (ctl7, /tmp scripts over the .rcg and the world
  // traces): 2-3 of helios-base's 9-10 entries into our by-line corner a
  // match were dribbles from x -24 with our nearest player 2.4-3.3 m away,
  // chasing (intercept) 14 player-cycles in the 10 cycles before each,
  // blocking 1. Beyond the pitch = off.
  double block_wide_min_abs_y = 1000.0;
  double block_wide_y_share = 0.6;
  // The chaser's run when their player controls the ball below
  // dribbler_max_x and self is farther than dribbler_close_dist from him:
  // the first point of his dribble path (from where he is, along the
  // ball's velocity -- or his own, or toward our goal centre -- at
  // dribbler_speed m/cycle, within the pitch) that self reaches by the
  // time he does, looking dribbler_max_cycles ahead; none there: the
  // intercept. The intercept aims at the ball rolling freely, which
  // slows while the dribbler carries it on. Session 25: our chaser
  // started goal-side of helios-base's winger and ended 3-11 m behind
  // him. Session 26 (rules_chase_path, 0.7): their dribbles into our
  // by-line corner 44 in 30 matches (56 in the default's 30), goals
  // against the same (66 and 63). 0 = off.
  double dribbler_speed = 0.0;
  int dribbler_max_cycles = 20;
  double dribbler_max_x = 0.0;
  double dribbler_close_dist = 2.0;
};

enum class PressRole {
  kNone,   // formation / marking
  kChase,  // intercept (the fastest of us)
  kBlock,  // stand on the dribble lane
};

class PressPolicy {
 public:
  explicit PressPolicy(const PressOptions& options = {}) : options_(options) {}

  // Self's role this cycle.
  PressRole Role(const DecisionContext& ctx) const;
  // Where the blocker stands.
  Vector2D BlockSpot(const DecisionContext& ctx) const;
  // Where the chaser runs to meet their dribbler on his path
  // (PressOptions::dribbler_speed); nullopt: intercept the ball.
  std::optional<Vector2D> DribblerPathSpot(const DecisionContext& ctx) const;

 private:
  PressOptions options_;
};

}  // namespace ss2d

#endif  // SS2D_SERVICE_BEHAVIOR_TEAM_PRESS_POLICY_H_
