#include "service/serving/model_factory.h"

#include "service/behavior/baseline_strategy.h"
#include "service/behavior/strategy_factory.h"
#include "service/world/fullstate_world_model.h"
#include "service/world/perception/perception_world_model.h"

namespace ss2d::serving {

absl::StatusOr<std::unique_ptr<WorldModel>> MakeWorldModelFor(const brain::v1::Hello& hello) {
  // Perception is the default; fullstate (ground truth) only when asked.
  if (hello.use_fullstate()) return MakeFullStateWorldModel();
  return MakePerceptionWorldModel();
}

WorldModelFactory WorldModelFactoryWith(PerceptionWorldModel::Options perception) {
  return
      [perception](const brain::v1::Hello& hello) -> absl::StatusOr<std::unique_ptr<WorldModel>> {
        if (hello.use_fullstate()) return MakeFullStateWorldModel();
        return MakePerceptionWorldModel(perception);
      };
}

absl::StatusOr<std::unique_ptr<Strategy>> MakeStrategyFor(const brain::v1::Hello& hello) {
  // Hello.strategy names one of MakeStrategy's ("chain", "rules",
  // "baseline"); "" and unknown names get the default strategy.
  if (std::unique_ptr<Strategy> named = MakeStrategy(hello.strategy())) return named;
  if (std::unique_ptr<Strategy> fallback = MakeStrategy(kDefaultStrategyName)) return fallback;
  return MakeBaselineStrategy();
}

SessionFactories DefaultSessionFactories(std::shared_ptr<StrategyStore> strategies) {
  SessionFactories factories;
  factories.world_model = &MakeWorldModelFor;
  factories.strategy = &MakeStrategyFor;
  if (strategies == nullptr) {
    StrategyStore::Options options;
    options.default_name = kDefaultStrategyName;
    strategies = std::make_shared<StrategyStore>(std::move(options));
  }
  factories.strategies = std::move(strategies);
  return factories;
}

}  // namespace ss2d::serving
