// PassCourse: checks one kick of the ball to a receive point for one
// receiver -- the common core of the pass and cross generators.
//
// For receive steps T = first_step .. first_step + step_range, the first
// ball speed covering the distance in exactly T cycles is tried (fastest
// ball first, as agent2d does). A step is accepted when the speed is
// between min_first_speed and ball_speed_max, the ball arrives slower than
// max_receive_speed, the receiver gets there in time, and no opponent
// controls the ball by cycle T + kick_count - 1 + opponent_margin (the
// physics intercept model on the ball's path vs every opponent).
// Stateless; thread-safe.
#ifndef SS2D_SERVICE_CHAIN_PASS_COURSE_H_
#define SS2D_SERVICE_CHAIN_PASS_COURSE_H_

#include "service/chain/chain_models.h"
#include "service/chain/cooperative_action.h"
#include "service/chain/predict_state.h"
#include "service/chain/reach_check.h"

namespace ss2d::chain {

struct PassCourseRequest {
  ActionKind kind = ActionKind::kPass;
  PassKind pass_kind = PassKind::kDirect;
  Vector2D target;
  // The receiver's cycles to reach `target` (0 when the ball comes to it).
  int receiver_cycles = 0;
  int step_range = 2;
  double min_first_speed = 1.0;
  double max_receive_speed = 2.0;
  int opponent_margin = 0;
  // Cycles beyond the rejection horizon over which the opponents' reach is
  // still measured, for the safety estimate.
  int safety_window = kSafetyWindow;
};

// True and *out filled when a step works. `kicker` holds the ball in
// `state`; `receiver` is the teammate that gets it.
bool CheckPassCourse(const ChainModels& models, const PredictState& state, const PlayerSnap& kicker,
                     const PlayerSnap& receiver, const PassCourseRequest& req,
                     CooperativeAction* out);

}  // namespace ss2d::chain

#endif  // SS2D_SERVICE_CHAIN_PASS_COURSE_H_
