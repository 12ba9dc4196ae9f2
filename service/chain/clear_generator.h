// ClearGenerator: a safe kick away from danger (agent2d's ClearGenerator,
// rewritten): the one-kick direction that keeps the ball away from the
// opponents longest.
//
// Active when the ball is behind max_ball_x or an opponent is within
// pressure_dist of it. Directions from min_angle to max_angle (global,
// HB clamps to +-110 deg) are tried at the fastest one-kick speed; each
// is scored by the first opponent's control cycle (intercept model), cut
// at the ball leaving the pitch or stopping. The best clear ends the
// chain and gives up possession (holder 0).
// Immutable after construction; thread-safe.
#ifndef SS2D_SERVICE_CHAIN_CLEAR_GENERATOR_H_
#define SS2D_SERVICE_CHAIN_CLEAR_GENERATOR_H_

#include "service/chain/action_generator.h"
#include "service/chain/chain_models.h"

namespace ss2d::chain {

class ClearGenerator : public ActionGenerator {
 public:
  struct Options {
    // Clears are generated while the chain has fewer than max_depth
    // actions (HB uses clears outside the chain, for the kicker only).
    int max_depth = 1;
    // Active behind this x (our frame; ours: our half minus a margin) ...
    double max_ball_x = -10.0;
    // ... or with an opponent this close to the ball (metres).
    double pressure_dist = 3.0;
    // Directions tried (global degrees, HB: +-110 deg, ~1 deg steps; 17
    // here keeps the cost low).
    int angles = 17;
    double min_angle = -110.0;
    double max_angle = 110.0;
    // Slower one-kick speeds are no clear.
    double min_speed = 1.2;
  };

  explicit ClearGenerator(const ChainModels& models);
  ClearGenerator(const ChainModels& models, const Options& options);

  const char* name() const override { return "clear"; }
  void Generate(const PredictState& state, int depth,
                std::vector<CooperativeAction>* out) const override;

 private:
  const ChainModels& models_;
  Options options_;
};

}  // namespace ss2d::chain

#endif  // SS2D_SERVICE_CHAIN_CLEAR_GENERATOR_H_
