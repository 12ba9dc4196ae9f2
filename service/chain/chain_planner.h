// ChainPlanner: the chain action ready to use -- owns the default
// generators (shoot, pass, cross, dribble, clear, hold, in that order),
// the DefaultFieldEvaluator, the SimpleOpponentPredictor and the search,
// all built from one ChainConfig.
//
// A learned opponent model or another evaluator can replace the defaults
// (set_opponent_predictor / set_evaluator; borrowed, must outlive the
// planner). One planner per session: not thread-safe, not copyable. The
// ChainModels are borrowed and shared.
#ifndef SS2D_SERVICE_CHAIN_CHAIN_PLANNER_H_
#define SS2D_SERVICE_CHAIN_CHAIN_PLANNER_H_

#include <memory>

#include "service/chain/action_chain_search.h"
#include "service/chain/chain_config.h"
#include "service/chain/chain_models.h"
#include "service/world/world_state.h"

namespace ss2d::chain {

class ChainPlanner {
 public:
  ChainPlanner(const ChainModels& models, const ChainConfig& config,
               const SearchClock* clock = nullptr);
  ChainPlanner(const ChainPlanner&) = delete;
  ChainPlanner& operator=(const ChainPlanner&) = delete;

  // Plans from `world` (PredictState::FromWorld) with the config's limits
  // and the given deadline.
  ChainResult Plan(const WorldState& world, SearchClock::TimePoint deadline);
  ChainResult Plan(const PredictState& root, const SearchLimits& limits);

  void set_opponent_predictor(const OpponentPredictor& predictor);
  void set_evaluator(const FieldEvaluator& evaluator);

  const ChainConfig& config() const { return config_; }
  const ChainModels& models() const { return models_; }

 private:
  const ChainModels& models_;
  ChainConfig config_;
  ShootGenerator shoot_;
  PassGenerator pass_;
  CrossGenerator cross_;
  DribbleGenerator dribble_;
  ClearGenerator clear_;
  HoldGenerator hold_;
  DefaultFieldEvaluator evaluator_;
  SimpleOpponentPredictor predictor_;
  std::unique_ptr<ActionChainSearch> search_;
};

}  // namespace ss2d::chain

#endif  // SS2D_SERVICE_CHAIN_CHAIN_PLANNER_H_
