// model_factory: the one place that picks a session's WorldModel and
// Strategy from its Hello.
//
// World model: perception (service/world/perception) by default; the
// fullstate model when Hello.use_fullstate is set. Strategy: Hello.strategy
// names one; "" and unknown names get kDefaultStrategyName (HelloAck.strategy tells
// the proxy which one it got). With a StrategyStore (the brain's default)
// the store resolves the strategy instead and can swap it at run time.
// Stateless; thread-safe.
#ifndef SS2D_SERVICE_SERVING_MODEL_FACTORY_H_
#define SS2D_SERVICE_SERVING_MODEL_FACTORY_H_

#include <memory>

#include "absl/status/statusor.h"
#include "service/behavior/strategy.h"
#include "service/serving/session.h"
#include "service/world/perception/perception_world_model.h"
#include "service/world/world_model.h"
#include "ss2d/brain/v1/session.pb.h"

namespace ss2d::serving {

absl::StatusOr<std::unique_ptr<WorldModel>> MakeWorldModelFor(const brain::v1::Hello& hello);

// MakeWorldModelFor, with `perception` as the options of every perception
// model (e.g. PerceptionWorldModel::Options::decide_on_truth, the ablation).
WorldModelFactory WorldModelFactoryWith(PerceptionWorldModel::Options perception);
absl::StatusOr<std::unique_ptr<Strategy>> MakeStrategyFor(const brain::v1::Hello& hello);

// {MakeWorldModelFor, MakeStrategyFor, `strategies`}; a null `strategies`
// gets a new store of the compiled-in strategies.
SessionFactories DefaultSessionFactories(std::shared_ptr<StrategyStore> strategies = nullptr);

}  // namespace ss2d::serving

#endif  // SS2D_SERVICE_SERVING_MODEL_FACTORY_H_
