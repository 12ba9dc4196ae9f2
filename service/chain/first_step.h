// PlanFirstStep: the command that starts the first action of a chain,
// solved exactly from the observed (root) state.
//
// Kicks (pass, cross, shoot, clear, dribble) become the kick giving the
// wanted first velocity in one step, or the first kick of a KickPlanner
// plan (which also corrects kick_count); when even that fails, the
// fastest one-step kick along the direction. Hold keeps FirstStep::kNone
// (the executing skill holds the ball). Stateless; thread-safe.
#ifndef SS2D_SERVICE_CHAIN_FIRST_STEP_H_
#define SS2D_SERVICE_CHAIN_FIRST_STEP_H_

#include "service/chain/chain_models.h"
#include "service/chain/cooperative_action.h"
#include "service/chain/predict_state.h"

namespace ss2d::chain {

// REQUIRES: root.exact and action->kicker_unum is a teammate of root.
void PlanFirstStep(const ChainModels& models, const PredictState& root, CooperativeAction* action);

}  // namespace ss2d::chain

#endif  // SS2D_SERVICE_CHAIN_FIRST_STEP_H_
