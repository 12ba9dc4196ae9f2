#include "service/strategy/strategy_definition.h"

#include <utility>

#include "absl/strings/str_cat.h"
#include "service/behavior/baseline_strategy.h"
#include "service/behavior/chain_strategy.h"
#include "service/behavior/strategy_factory.h"

namespace ss2d {
namespace {

std::shared_ptr<const StrategyDefinition> Make(std::string name, std::string planner,
                                               StrategyConfig config, std::string description) {
  auto definition = std::make_shared<StrategyDefinition>();
  definition->name = std::move(name);
  definition->planner = std::move(planner);
  definition->config = std::move(config);
  definition->description = std::move(description);
  return definition;
}

}  // namespace

absl::StatusOr<std::unique_ptr<Strategy>> BuildStrategy(const StrategyDefinition& definition) {
  if (definition.make_for_test) return definition.make_for_test();
  if (definition.planner == kPlannerBaseline) return MakeBaselineStrategy();
  if (definition.planner == kPlannerRules) {
    return std::make_unique<ChainStrategy>(definition.config, nullptr);
  }
  if (definition.planner == kPlannerChain) {
    return std::make_unique<ChainStrategy>(definition.config,
                                           MakeChainOnBallPlanner(definition.config));
  }
  return absl::InvalidArgumentError(absl::StrCat("strategy '", definition.name,
                                                 "' names an unknown planner '", definition.planner,
                                                 "' (known: rules, chain, baseline)"));
}

std::vector<std::shared_ptr<const StrategyDefinition>> CompiledInDefinitions() {
  return {
      Make("rules", kPlannerRules, {}, "rule-based on-ball planner, the default team"),
      Make("chain", kPlannerChain, {}, "chain-action search on the ball (service/chain)"),
      Make("rules_classic", kPlannerRules, ClassicRulesConfig({}),
           "rules with the defence parameters of the first matches (A/B reference)"),
      Make("rules_goal_side_marks", kPlannerRules, GoalSideMarksConfig({}),
           "rules with straight goal-side marks, no zones (A/B reference of the zone marking)"),
      Make("baseline", kPlannerBaseline, {}, "the first BaselineStrategy"),
  };
}

std::shared_ptr<const StrategyDefinition> CompiledInDefinition(const std::string& name) {
  for (std::shared_ptr<const StrategyDefinition>& definition : CompiledInDefinitions()) {
    if (definition->name == name) return std::move(definition);
  }
  return nullptr;
}

}  // namespace ss2d
