#include "service/behavior/strategy_factory.h"

#include "service/behavior/baseline_strategy.h"
#include "service/behavior/chain_strategy.h"

namespace ss2d {

namespace {

// The defence before session 14: man marking, no narrowing, no midfield
// screen (the A/B references below were measured with it).
void ManMarkingDefence(StrategyConfig& config) {
  config.mark_in_defence = true;
  config.formation.holding_mid_gap = 0.0;
  config.formation.mid_gap = 0.0;
  config.formation.back_narrow_min = 1.0;
  config.formation.mid_narrow_min = 1.0;
}

}  // namespace

StrategyConfig ClassicRulesConfig(StrategyConfig config) {
  ManMarkingDefence(config);
  config.press.block_x = -1e9;          // no dribble-lane block
  config.formation.max_line_gap = 1e9;  // no step-up
  config.tackle.min_probability = 0.8;
  config.tackle.min_probability_danger = 0.6;
  config.rules.perception_pass_margin = config.rules.pass_margin;
  config.press_x = -20.0;
  config.goalie.min_catch_probability = 0.9;
  config.goalie.max_guard_dist = 8.0;
  return config;
}

StrategyConfig GoalSideMarksConfig(StrategyConfig config) {
  ManMarkingDefence(config);
  config.marking.ball_side_weight = 0.0;
  config.marking.cover_zones = false;
  return config;
}

std::unique_ptr<Strategy> MakeStrategy(const std::string& name, const StrategyConfig& config) {
  if (name == "baseline") return MakeBaselineStrategy();
  if (name == "rules") return std::make_unique<ChainStrategy>(config, nullptr);
  if (name == "rules_classic") {
    return std::make_unique<ChainStrategy>(ClassicRulesConfig(config), nullptr);
  }
  if (name == "rules_goal_side_marks") {
    return std::make_unique<ChainStrategy>(GoalSideMarksConfig(config), nullptr);
  }
  if (name == "chain")
    return std::make_unique<ChainStrategy>(config, MakeChainOnBallPlanner(config));
  return nullptr;
}

std::vector<std::string> StrategyNames() {
  return {"chain", "rules", "rules_classic", "rules_goal_side_marks", "baseline"};
}

}  // namespace ss2d
