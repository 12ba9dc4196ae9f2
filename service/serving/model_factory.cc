#include "service/serving/model_factory.h"

#include "service/behavior/baseline_strategy.h"
#include "service/world/fullstate_world_model.h"
#include "service/world/perception/perception_world_model.h"

namespace ss2d::serving {

absl::StatusOr<std::unique_ptr<WorldModel>> MakeWorldModelFor(const brain::v1::Hello& hello) {
  // Perception is the default; fullstate (ground truth) only when asked.
  if (hello.use_fullstate()) return MakeFullStateWorldModel();
  return MakePerceptionWorldModel();
}

absl::StatusOr<std::unique_ptr<Strategy>> MakeStrategyFor(const brain::v1::Hello& /*hello*/) {
  // Only the baseline exists so far; every name gets it.
  return MakeBaselineStrategy();
}

SessionFactories DefaultSessionFactories() {
  return {&MakeWorldModelFor, &MakeStrategyFor, /*world_trace_dir=*/""};
}

}  // namespace ss2d::serving
