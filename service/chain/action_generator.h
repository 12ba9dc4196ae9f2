// ActionGenerator: the interface of everything that proposes the next
// action of a chain from a predicted state.
//
// Implementations are immutable after construction and thread-safe; they
// only append to the output vector (the search reuses one vector, so a
// generator should not allocate per candidate).
#ifndef SS2D_SERVICE_CHAIN_ACTION_GENERATOR_H_
#define SS2D_SERVICE_CHAIN_ACTION_GENERATOR_H_

#include <cmath>
#include <vector>

#include "service/chain/cooperative_action.h"
#include "service/chain/predict_state.h"

namespace ss2d::chain {

class ActionGenerator {
 public:
  virtual ~ActionGenerator() = default;
  virtual const char* name() const = 0;
  // Appends to *out the actions the holder of `state` can start when the
  // chain so far has `depth` actions (0 = the first action). Appends
  // nothing when the state has no holder.
  virtual void Generate(const PredictState& state, int depth,
                        std::vector<CooperativeAction>* out) const = 0;
};

// True when `p` lies inside the pitch with `margin` metres to spare.
inline bool InsidePitch(const ServerParam& sp, const Vector2D& p, double margin) {
  return std::abs(p.x) <= sp.pitch_length * 0.5 - margin &&
         std::abs(p.y) <= sp.pitch_width * 0.5 - margin;
}

}  // namespace ss2d::chain

#endif  // SS2D_SERVICE_CHAIN_ACTION_GENERATOR_H_
