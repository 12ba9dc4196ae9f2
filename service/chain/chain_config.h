// ChainConfig: every tunable of the chain action in one value -- the
// generators' Options, the evaluator's weights, the opponent predictor
// and the search budgets. The strategy loads one per team and passes it
// by const& to ChainPlanner. Defaults follow helios-base (max_depth 4,
// max_nodes 500); each field's provenance is in its Options struct.
#ifndef SS2D_SERVICE_CHAIN_CHAIN_CONFIG_H_
#define SS2D_SERVICE_CHAIN_CHAIN_CONFIG_H_

#include "service/chain/action_chain_search.h"
#include "service/chain/clear_generator.h"
#include "service/chain/cross_generator.h"
#include "service/chain/dribble_generator.h"
#include "service/chain/field_evaluator.h"
#include "service/chain/hold_generator.h"
#include "service/chain/pass_generator.h"
#include "service/chain/predict_state.h"
#include "service/chain/shoot_generator.h"

namespace ss2d::chain {

struct ChainConfig {
  ShootGenerator::Options shoot;
  PassGenerator::Options pass;
  CrossGenerator::Options cross;
  DribbleGenerator::Options dribble;
  ClearGenerator::Options clear;
  HoldGenerator::Options hold;
  DefaultFieldEvaluator::Options evaluator;
  SimpleOpponentPredictor::Options opponents;
  // limits.max_depth = 4, limits.max_nodes = 500 (HB defaults).
  ActionChainSearch::Options search;
};

}  // namespace ss2d::chain

#endif  // SS2D_SERVICE_CHAIN_CHAIN_CONFIG_H_
