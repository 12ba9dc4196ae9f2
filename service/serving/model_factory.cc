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

absl::StatusOr<std::unique_ptr<Strategy>> MakeStrategyFor(const brain::v1::Hello& hello) {
  // Hello.strategy names one of MakeStrategy's ("chain", "rules",
  // "baseline"); "" and unknown names get the default strategy.
  if (std::unique_ptr<Strategy> named = MakeStrategy(hello.strategy())) return named;
  if (std::unique_ptr<Strategy> fallback = MakeStrategy(kDefaultStrategyName)) return fallback;
  return MakeBaselineStrategy();
}

SessionFactories DefaultSessionFactories() {
  return {&MakeWorldModelFor, &MakeStrategyFor, /*world_trace_dir=*/"", /*record_dir=*/""};
}

}  // namespace ss2d::serving
