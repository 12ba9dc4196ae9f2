#include "service/behavior/strategy_factory.h"

#include "service/behavior/baseline_strategy.h"
#include "service/behavior/chain_strategy.h"

namespace ss2d {

std::unique_ptr<Strategy> MakeStrategy(const std::string& name, const StrategyConfig& config) {
  if (name == "baseline") return MakeBaselineStrategy();
  if (name == "rules") return std::make_unique<ChainStrategy>(config, nullptr);
  if (name == "chain")
    return std::make_unique<ChainStrategy>(config, MakeChainOnBallPlanner(config));
  return nullptr;
}

std::vector<std::string> StrategyNames() { return {"chain", "rules", "baseline"}; }

}  // namespace ss2d
