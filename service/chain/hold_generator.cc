#include "service/chain/hold_generator.h"

#include <algorithm>

#include "service/chain/reach_check.h"

namespace ss2d::chain {

CooperativeAction MakeHoldAction(const ChainModels& models, const PredictState& state) {
  CooperativeAction a;
  a.kind = ActionKind::kHold;
  a.kicker_unum = state.holder_unum;
  a.receiver_unum = state.holder_unum;
  a.ball_start = state.ball_pos;
  a.target = state.ball_pos;
  a.duration_cycles = 1;
  a.final_action = true;
  int nearest = InterceptResult::kNever;
  for (int i = 0; i < state.num_opponents; ++i) {
    nearest = std::min(nearest, CyclesToPoint(models, state.opponents[static_cast<size_t>(i)],
                                              false, state.ball_pos));
  }
  a.opponent_margin = std::min(nearest - 1, 100);
  a.safety = nearest >= InterceptResult::kNever ? 1.0 : SafetyFromMargin(a.opponent_margin);
  return a;
}

HoldGenerator::HoldGenerator(const ChainModels& models) : HoldGenerator(models, Options()) {}

HoldGenerator::HoldGenerator(const ChainModels& models, const Options& options)
    : models_(models), options_(options) {}

void HoldGenerator::Generate(const PredictState& state, int depth,
                             std::vector<CooperativeAction>* out) const {
  if (depth >= options_.max_depth || state.holder() == nullptr) return;
  out->push_back(MakeHoldAction(models_, state));
}

}  // namespace ss2d::chain
