#include "service/serving/model_factory.h"

#include "service/behavior/baseline_strategy.h"
#include "service/world/fullstate_world_model.h"

namespace ss2d::serving {

absl::StatusOr<std::unique_ptr<WorldModel>> MakeWorldModelFor(const brain::v1::Hello& hello) {
  if (!hello.use_fullstate()) {
    // TODO: the perception model (service/world/perception) once it exists.
    return MakeFullStateWorldModel();
  }
  return MakeFullStateWorldModel();
}

absl::StatusOr<std::unique_ptr<Strategy>> MakeStrategyFor(const brain::v1::Hello& /*hello*/) {
  // Only the baseline exists so far; every name gets it.
  return MakeBaselineStrategy();
}

SessionFactories DefaultSessionFactories() { return {&MakeWorldModelFor, &MakeStrategyFor}; }

}  // namespace ss2d::serving
