// HoldGenerator: keep the ball for one cycle (agent2d's fallback
// "defaultHold"), a final action that is always possible.
//
// The safety estimate comes from the nearest opponent's cycles to the
// ball (intercept model). The search also uses MakeHoldAction as its
// fallback, so a chain is returned even when no node was evaluated.
// Immutable after construction; thread-safe.
#ifndef SS2D_SERVICE_CHAIN_HOLD_GENERATOR_H_
#define SS2D_SERVICE_CHAIN_HOLD_GENERATOR_H_

#include "service/chain/action_generator.h"
#include "service/chain/chain_models.h"

namespace ss2d::chain {

// The hold action of `state`'s holder (kicker/receiver 0 when nobody
// holds the ball).
CooperativeAction MakeHoldAction(const ChainModels& models, const PredictState& state);

class HoldGenerator : public ActionGenerator {
 public:
  struct Options {
    // Hold is generated while the chain has fewer than max_depth actions
    // (1 = only as the first action: deeper, every state's own value
    // already stands for "stop here").
    int max_depth = 1;
  };

  explicit HoldGenerator(const ChainModels& models);
  HoldGenerator(const ChainModels& models, const Options& options);

  const char* name() const override { return "hold"; }
  void Generate(const PredictState& state, int depth,
                std::vector<CooperativeAction>* out) const override;

 private:
  const ChainModels& models_;
  Options options_;
};

}  // namespace ss2d::chain

#endif  // SS2D_SERVICE_CHAIN_HOLD_GENERATOR_H_
