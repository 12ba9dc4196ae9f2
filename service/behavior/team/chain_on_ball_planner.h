// ChainOnBallPlanner: the on-ball decision from the chain-action search
// (service/chain ChainPlanner): the first action of the best chain,
// translated to an OnBallAction for the skills (kicks are re-solved by
// the KickExecutor from the observed ball, so the chain's first_step is
// not needed). In set plays, chains whose first action is not a one-kick
// action fall back to the rule-based planner. With pressed_hold_dist > 0,
// a chain that would hold the ball with an opponent within that distance
// of it hands the decision to the rules too (they clear or pass); so does
// a ball behind the rules line (set_rules_below_x: the rules' safe passes
// and clears in our half, the search where the attack needs it).
//
// Owns the ChainModels and the planner, rebuilt when the match parameters
// change. One per player session; not thread-safe.
#ifndef SS2D_SERVICE_BEHAVIOR_TEAM_CHAIN_ON_BALL_PLANNER_H_
#define SS2D_SERVICE_BEHAVIOR_TEAM_CHAIN_ON_BALL_PLANNER_H_

#include <limits>
#include <memory>

#include "service/behavior/team/on_ball_planner.h"
#include "service/behavior/team/rule_based_planner.h"
#include "service/chain/chain_config.h"
#include "service/chain/chain_models.h"
#include "service/chain/chain_planner.h"

namespace ss2d {

class ChainOnBallPlanner : public OnBallPlanner {
 public:
  ChainOnBallPlanner(const chain::ChainConfig& config, const RuleBasedPlannerOptions& rules,
                     double pressed_hold_dist = 0.0,
                     const StaminaPolicy& stamina = StaminaPolicy());

  const char* name() const override { return "chain"; }
  OnBallAction Plan(const DecisionContext& ctx, const OnBallRequest& request) override;

  // The rules decide while the ball is at x < `x` (our side attacks +x);
  // -infinity (the default): the chain decides everywhere.
  void set_rules_below_x(double x) { rules_below_x_ = x; }

  // The chain action as an OnBallAction.
  static OnBallAction Translate(const chain::CooperativeAction& a);

 private:
  chain::ChainConfig config_;
  RuleBasedOnBallPlanner rules_;
  double pressed_hold_dist_ = 0.0;
  double rules_below_x_ = -std::numeric_limits<double>::infinity();
  std::unique_ptr<chain::ChainModels> models_;
  std::unique_ptr<chain::ChainPlanner> planner_;
  const SkillModels* built_for_ = nullptr;
};

}  // namespace ss2d

#endif  // SS2D_SERVICE_BEHAVIOR_TEAM_CHAIN_ON_BALL_PLANNER_H_
