// Built when the chain library (service/chain) is not part of the build:
// "chain" then plays with the rule-based planner.
#include "service/behavior/strategy_factory.h"

namespace ss2d {

std::unique_ptr<OnBallPlanner> MakeChainOnBallPlanner(const StrategyConfig& /*config*/) {
  return nullptr;
}

}  // namespace ss2d
