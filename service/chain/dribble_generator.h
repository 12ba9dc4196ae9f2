// DribbleGenerator: one kick that puts the ball where the holder will be
// after turning and dashing n times (agent2d's ShortDribbleGenerator,
// rewritten).
//
// For each of `directions` dash directions relative to the body (needing
// at most max_turns turns) and each dash count from max_dash down to
// min_dash, the holder's body is simulated exactly (PlayerModel: the kick
// cycle's drift, the turns, full-power dashes); the trap point lies
// player_size + ball_size + trap_margin_factor * kickable_margin ahead of
// it. The kick that makes the ball arrive there in 1 + turns + dashes
// cycles must be possible in one kick and must not hit the holder; the
// dribble is rejected when any opponent controls the ball on its path by
// that cycle + opponent_margin (the physics intercept model). Per
// direction the longest safe dribble is kept.
// Immutable after construction; thread-safe.
#ifndef SS2D_SERVICE_CHAIN_DRIBBLE_GENERATOR_H_
#define SS2D_SERVICE_CHAIN_DRIBBLE_GENERATOR_H_

#include "service/chain/action_generator.h"
#include "service/chain/chain_models.h"

namespace ss2d::chain {

class DribbleGenerator : public ActionGenerator {
 public:
  struct Options {
    // Dribbles are generated while the chain has fewer than max_depth
    // actions (HB: first action only; Cyrus adds a simple dribble deeper).
    int max_depth = 4;
    // Dash directions evenly spread around the body (Cyrus paper: 30 deg
    // steps; HB 16, CT 32).
    int directions = 12;
    // In predicted (non-root) states, where the holder's body is only
    // guessed, a coarser set keeps the per-node cost low (ours).
    int deep_directions = 8;
    // Dash counts tried per direction, longest first (HB 4..2; CT up to
    // 7 and more in open areas).
    int max_dash = 8;
    int min_dash = 2;
    int dash_step = 2;
    // Directions needing more turns are skipped (HB skips >= 3).
    int max_turns = 1;
    // Trap point: player_size + ball_size + this * kickable_margin ahead of
    // the player (HB: 0.2).
    double trap_margin_factor = 0.2;
    // Reject when an opponent controls the ball by the trap cycle + margin
    // (ours: one cycle for the first touch after the trap).
    int opponent_margin = 1;
    // Trap points must be this far inside the pitch lines (metres).
    double pitch_margin = 1.0;
  };

  explicit DribbleGenerator(const ChainModels& models);
  DribbleGenerator(const ChainModels& models, const Options& options);

  const char* name() const override { return "dribble"; }
  void Generate(const PredictState& state, int depth,
                std::vector<CooperativeAction>* out) const override;

 private:
  const ChainModels& models_;
  Options options_;
};

}  // namespace ss2d::chain

#endif  // SS2D_SERVICE_CHAIN_DRIBBLE_GENERATOR_H_
