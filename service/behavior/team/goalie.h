// Goalie: our goalkeeper's whole behaviour.
//
//  - catch: in play_on, a ball inside our penalty area that the best catch
//    direction (BestCatchDirection) takes with at least min_catch_probability,
//    not within catch_ban_cycle of the last attempt, and not after a
//    teammate's kick (back_pass);
//  - a kickable ball it may not catch: the on-ball planner (clear or pass);
//  - a loose ball in or entering our penalty area that it reaches first:
//    intercept;
//  - after its catch (our free kick with the ball at the goalie): one
//    `move` (goalie_max_moves = 2) to a spot inside the penalty area on the
//    side with fewer opponents, wait, then kick -- the planner's safe pass
//    or a long clearance (one kick: a second touch is a free_kick_fault);
//  - a shot (the ball's path crosses our goal line inside the mouth):
//    intercept it, whoever else might reach it;
//  - otherwise stand on the bisector of the ball--posts angle, advanced
//    toward the ball (narrowing the angle), nearer the goal the closer the
//    ball; there the body is square to the ball line (a shot to either
//    side needs no turn: forward or back dash).
// Stateful (catch and move memory); one per goalie; not thread-safe.
#ifndef SS2D_SERVICE_BEHAVIOR_TEAM_GOALIE_H_
#define SS2D_SERVICE_BEHAVIOR_TEAM_GOALIE_H_

#include <optional>

#include "service/action/player_commands.h"
#include "service/behavior/skills/decision_context.h"
#include "service/behavior/skills/stamina_policy.h"
#include "service/behavior/team/on_ball_executor.h"
#include "service/behavior/team/on_ball_planner.h"

namespace ss2d {

struct GoalieOptions {
  // (0.9 let fast shots through the catch area in the first matches.)
  double min_catch_probability = 0.5;
  // Keep this inside the penalty area lines for catching (metres; the
  // referee calls catch_fault outside).
  double catch_area_margin = 0.5;
  // Guard spot: on the bisector of the ball--posts angle, this share of
  // the ball's distance from the bisector's goal-line point, within
  // [min_guard_dist, max_guard_dist] of it.
  // (On the ball--centre line, 0.12 / 6 m and 0.25 / 8 m let 15 m shots
  // to the post past the goalie in the first matches vs helios-base.)
  // (0.35 / 9 m on the bisector: 0-19, the goalie could not get across
  // after a switch of play or a cut-back from the by-line.)
  double guard_share = 0.25;
  double min_guard_dist = 1.5;
  double max_guard_dist = 6.0;
  // A shot: the ball's path crosses our goal line within the mouth plus
  // this margin (metres) within shot_horizon cycles.
  double shot_post_margin = 1.0;
  int shot_horizon = 30;
  // After a catch: move to (after_catch_x, +-after_catch_y).
  double after_catch_x = -40.0;
  double after_catch_y = 12.0;
  // Cycles to wait after the catch before kicking (teammates move up).
  int after_catch_wait_cycles = 20;
  // Chase a loose ball only while its intercept point is inside our
  // penalty area extended by this (metres).
  double chase_area_margin = 2.0;
  double arrive_dist = 0.6;
  // At the guard spot, face perpendicular to the ball line unless the
  // body is already within this of it (degrees; turning costs a cycle the
  // shot does not give).
  double square_tolerance = 20.0;
  // Answer a ball on its way into the goal (a shot, or a pass across the
  // box) by intercepting only when the goalie gets it no later than this
  // many cycles after their fastest; otherwise an opponent will touch it
  // first (a lay-off, a trap and shot) and the goalie stays on its guard
  // spot. A large value: always (the first matches' behaviour, when the
  // goalie ran out to passes their forwards then shot past it).
  int shot_chase_lead = 100;
  // Guard the point where their fastest player gets the ball (when they
  // get it before us) instead of the ball's current position.
  bool guard_their_ball_point = false;
};

class Goalie {
 public:
  explicit Goalie(const GoalieOptions& options = {}) : options_(options) {}

  // `elapsed`: cycles since the play mode began. `teammate_kicked_last`:
  // the last touch was ours (a catch would be a back pass).
  BodyCmd Decide(const DecisionContext& ctx, int elapsed, bool teammate_kicked_last,
                 OnBallPlanner& planner, OnBallExecutor& executor, const StaminaPolicy& stamina,
                 std::optional<KickReport>* kick);

  // The guard spot for the ball at `ball`.
  Vector2D GuardSpot(const Vector2D& ball, const ServerParam& sp) const;
  // The turn that puts the body square to the ball line (or none).
  BodyCmd SquareToBall(const DecisionContext& ctx) const;
  // True when the ball, moving freely, crosses our goal line inside the
  // mouth (a shot on goal).
  bool ShotOnGoal(const DecisionContext& ctx) const;
  // True when a catch (direction dir relative to the body) is worth it now.
  std::optional<CatchCmd> CatchNow(const DecisionContext& ctx, bool teammate_kicked_last) const;

 private:
  GoalieOptions options_;
  int last_catch_attempt_ = -1000;
  int last_move_cycle_ = -1000;
};

}  // namespace ss2d

#endif  // SS2D_SERVICE_BEHAVIOR_TEAM_GOALIE_H_
