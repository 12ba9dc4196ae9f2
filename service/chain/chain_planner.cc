#include "service/chain/chain_planner.h"

namespace ss2d::chain {

ChainPlanner::ChainPlanner(const ChainModels& models, const ChainConfig& config,
                           const SearchClock* clock)
    : models_(models),
      config_(config),
      shoot_(models, config.shoot),
      pass_(models, config.pass),
      cross_(models, config.cross),
      dribble_(models, config.dribble),
      clear_(models, config.clear),
      hold_(models, config.hold),
      evaluator_(models, config.evaluator),
      predictor_(models, config.opponents) {
  search_ = std::make_unique<ActionChainSearch>(
      models,
      std::vector<const ActionGenerator*>{&shoot_, &pass_, &cross_, &dribble_, &clear_, &hold_},
      evaluator_, predictor_, config.search, clock);
}

ChainResult ChainPlanner::Plan(const WorldState& world, SearchClock::TimePoint deadline) {
  return search_->Search(
      PredictState::FromWorld(world, models_, config_.opponents.StalenessAt(world.ball.pos.x)),
      deadline);
}

ChainResult ChainPlanner::Plan(const PredictState& root, const SearchLimits& limits) {
  return search_->Search(root, limits);
}

void ChainPlanner::set_opponent_predictor(const OpponentPredictor& predictor) {
  search_->set_predictor(predictor);
}

void ChainPlanner::set_evaluator(const FieldEvaluator& evaluator) {
  search_->set_evaluator(evaluator);
}

}  // namespace ss2d::chain
