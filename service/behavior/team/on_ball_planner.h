// OnBallPlanner: decides what the ball holder does with the ball -- the
// first action of a plan, in a form the skills execute (ActionExecutor).
//
// Implementations: RuleBasedOnBallPlanner (shoot / safe pass / dribble /
// clear rules) and ChainOnBallPlanner (the first action of the best chain
// of service/chain). `set_play` restricts the plan to one-kick actions
// (a second touch in a set play is a free_kick_fault). Stateful
// implementations are per player; not thread-safe.
#ifndef SS2D_SERVICE_BEHAVIOR_TEAM_ON_BALL_PLANNER_H_
#define SS2D_SERVICE_BEHAVIOR_TEAM_ON_BALL_PLANNER_H_

#include <chrono>
#include <optional>

#include "service/behavior/skills/decision_context.h"

namespace ss2d {

struct OnBallAction {
  enum class Kind { kShoot, kPass, kDribble, kHold, kClear };
  Kind kind = Kind::kHold;
  // Where the ball goes (shoot/pass/clear/dribble trap point).
  Vector2D target;
  // Ball speed right after the (last) kick, m/cycle.
  double first_speed = 0.0;
  // Most kicks to use (1 in set plays).
  int max_kicks = 3;
  int receiver_unum = 0;
  // Dribble: global dash direction and counts.
  double dash_dir = 0.0;
  int turns = 0;
  int dashes = 0;
  // Dribble: the power of every dash, as the planner simulated them.
  double dash_power = 100.0;
  // The planner's value of the action (for logs and tests).
  double value = 0.0;
  // Search effort (chain planner), for DecisionStats.
  int nodes = 0;
  int depth = 0;
};

const char* ToString(OnBallAction::Kind kind);
// The decision trace's intent for a plan in play: "on_ball_" + ToString.
const char* IntentName(OnBallAction::Kind kind);

struct OnBallRequest {
  bool set_play = false;
  std::chrono::steady_clock::time_point deadline = std::chrono::steady_clock::time_point::max();
};

class OnBallPlanner {
 public:
  virtual ~OnBallPlanner() = default;
  virtual const char* name() const = 0;
  // REQUIRES: ctx.kickable().
  virtual OnBallAction Plan(const DecisionContext& ctx, const OnBallRequest& request) = 0;
};

}  // namespace ss2d

#endif  // SS2D_SERVICE_BEHAVIOR_TEAM_ON_BALL_PLANNER_H_
