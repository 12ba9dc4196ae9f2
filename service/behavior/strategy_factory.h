// MakeStrategy: the strategies by name, for the serving layer.
//
//   "chain"     ChainStrategy with the chain-action planner (service/chain)
//               on the ball; falls back to "rules" when the chain library
//               is not built in.
//   "rules"     ChainStrategy with the rule-based on-ball planner.
//   "rules_classic"  "rules" with the defence parameters of the first
//               matches (no dribble-lane block, no back-line step-up,
//               tackles from 0.8 / 0.6, pass margin 1 on perception, a
//               second chaser from x -20, catches from 0.9, goalie out to
//               8 m): the A/B reference for docs/TEAM.md.
//   "rules_goal_side_marks"  "rules" with the marking of m1-v6 (marks
//               straight goal-side, no cut-back / far-post zones): the A/B
//               reference of the zone marking.
//   "baseline"  the first BaselineStrategy.
// Unknown names give nullptr. Thread-safe (no shared state).
#ifndef SS2D_SERVICE_BEHAVIOR_STRATEGY_FACTORY_H_
#define SS2D_SERVICE_BEHAVIOR_STRATEGY_FACTORY_H_

#include <memory>
#include <string>
#include <vector>

#include "service/behavior/strategy.h"
#include "service/behavior/strategy_config.h"
#include "service/behavior/team/on_ball_planner.h"

namespace ss2d {

// The strategy a session gets when its Hello names none: "rules" plays
// better than "chain" so far against helios-base (docs/TEAM.md).
inline constexpr char kDefaultStrategyName[] = "rules";

std::unique_ptr<Strategy> MakeStrategy(const std::string& name, const StrategyConfig& config = {});
std::vector<std::string> StrategyNames();

// `config` with the "rules_classic" parameters. Both A/B references keep the
// defence they were measured with: man marking (mark_in_defence), no
// narrowing and no midfield screen (the defaults before session 14).
StrategyConfig ClassicRulesConfig(StrategyConfig config);
// `config` with the "rules_goal_side_marks" marking.
StrategyConfig GoalSideMarksConfig(StrategyConfig config);

// The chain-action on-ball planner, or nullptr when the chain library is
// not part of this build (defined in chain_on_ball_planner.cc or
// no_chain_on_ball_planner.cc).
std::unique_ptr<OnBallPlanner> MakeChainOnBallPlanner(const StrategyConfig& config);

}  // namespace ss2d

#endif  // SS2D_SERVICE_BEHAVIOR_STRATEGY_FACTORY_H_
