// Strategy: decides one player's commands from its WorldState.
//
// A strategy bundles everything that makes the team play (formation, the
// on-ball planner, off-ball movement, defensive assignment, budgets). One
// instance per session: it may keep memory across cycles of that player.
// Decide must return within `budget.deadline`; it is not thread-safe.
// The serving layer attaches the team's shared decisions (SetTeam) so that
// a strategy may follow one decision per team and cycle.
#ifndef SS2D_SERVICE_BEHAVIOR_STRATEGY_H_
#define SS2D_SERVICE_BEHAVIOR_STRATEGY_H_

#include <chrono>
#include <memory>
#include <optional>
#include <string>

#include "service/action/player_commands.h"
#include "service/params/match_params.h"
#include "service/world/world_state.h"

namespace ss2d {

class TeamDecisions;

struct DecisionBudget {
  // Wall-clock time by which Decide must have returned.
  std::chrono::steady_clock::time_point deadline = std::chrono::steady_clock::time_point::max();
};

// What a decision did, for profiling.
struct DecisionStats {
  int nodes_expanded = 0;
  int depth_reached = 0;
  // Wall time of the on-ball planner (the search) in this decision, in
  // microseconds; 0 when the player did not plan with the ball.
  int64_t search_us = 0;
  // Which rule chose the body command ("intercept", "position", "tackle",
  // ...: a static string of the strategy, "" when it does not say), for
  // the decision trace.
  const char* intent = "";
  // The decision's own intercept estimates (its world): self, fastest
  // teammate, fastest opponent; InterceptResult::kNever when none, -1 when
  // the strategy does not say.
  int self_cycles = -1;
  int teammate_cycles = -1;
  int opponent_cycles = -1;
  // The point a go-to command of this decision heads for (a formation
  // home, a support or mark spot, a block), for the decision trace; unset
  // when the body command is not a run to a point.
  std::optional<Vector2D> target;
};

class Strategy {
 public:
  virtual ~Strategy() = default;
  virtual std::string name() const = 0;
  virtual PlayerCommands Decide(const WorldState& world, const MatchParams& params,
                                const DecisionBudget& budget, DecisionStats* stats) = 0;
  // The shared decisions of this player's team (team/team_decisions.h),
  // set before the first Decide and again on every new instance; null:
  // the player decides alone. A strategy that does not coordinate with
  // its team ignores it.
  virtual void SetTeam(std::shared_ptr<TeamDecisions> /*team*/) {}
};

}  // namespace ss2d

#endif  // SS2D_SERVICE_BEHAVIOR_STRATEGY_H_
