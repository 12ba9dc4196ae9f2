// Reach checks shared by the generators: when the first opponent controls
// a kicked ball, how long a player needs to reach a point, and how many
// kicks a ball speed needs.
//
// Every check runs the physics intercept model (InterceptEstimator: turn
// then dash, exact noise-free rcssserver motion) on the ball's path; a
// cheap geometric bound skips opponents that cannot reach the path's
// segment in time. Stateless free functions; thread-safe.
#ifndef SS2D_SERVICE_CHAIN_REACH_CHECK_H_
#define SS2D_SERVICE_CHAIN_REACH_CHECK_H_

#include "service/chain/chain_models.h"
#include "service/chain/predict_state.h"
#include "service/physics/ball_model.h"
#include "service/physics/intercept_table.h"

namespace ss2d::chain {

// Cycles beyond an action's rejection horizon over which the opponents'
// reach is still measured, for its safety estimate (SafetyFromMargin(4)
// is already ~0.97).
inline constexpr int kSafetyWindow = 4;

struct OpponentReach {
  // Cycles after the ball's release; InterceptResult::kNever when nobody
  // reaches it within the horizon.
  int cycles = InterceptResult::kNever;
  int index = -1;  // into PredictState::opponents
};

InterceptPlayer ToInterceptPlayer(const PlayerSnap& p, bool ours);

// The first opponent of `state` to control the ball released at
// `ball.pos` with `ball.vel` (cycle 0 = the release), considering only
// cycles <= `horizon` (clamped to ChainModels::kMaxCycles). A stale
// opponent (stale_cycles > 0) may be that many cycles of running nearer:
// its intercept cycles less stale_cycles, and when it cannot reach the
// ball from where it was seen, the first cycle the ball comes within its
// dash reach of stale_cycles more (turns ignored).
OpponentReach FirstOpponentReach(const ChainModels& models, const PredictState& state,
                                 const BallKinematics& ball, int horizon);

// Cycles `player` needs to control a still ball at `point` (kNever if not
// within ChainModels::kMaxCycles).
int CyclesToPoint(const ChainModels& models, const PlayerSnap& player, bool ours,
                  const Vector2D& point);

// The fastest first speed along `dir` one kick of `kicker` gives: exact
// from the observed geometry in an exact (root) state, the type's typical
// one-kick speed otherwise.
double OneKickSpeed(const ChainModels& models, const PredictState& state, const PlayerSnap& kicker,
                    double dir);

// Kicks needed for first speed `speed` given the one-kick maximum: 1 if
// one kick suffices, else 2 (<= 2.5 m/cycle) or 3 (agent2d's thresholds,
// HB strict_check_pass_generator); 0 when above ball_speed_max.
int KickCountFor(double speed, double one_kick_speed, double speed_max);

}  // namespace ss2d::chain

#endif  // SS2D_SERVICE_CHAIN_REACH_CHECK_H_
