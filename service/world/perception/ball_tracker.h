// BallTracker: the ball's position and velocity (our frame) from `(b)`
// observations, teammates' say messages and decay-based prediction.
//
// Observation model (rcssserver visualsenderplayer.cpp QuantizeObservation):
// the ball is at self + polar(dist, face + dir); DistChg/DirChg are the
// radial and angular velocity of (ball_vel - self_vel), so
//   ball_vel = self_vel + DistChg * e + (DirChg[rad] * dist) * e_perp.
// A close-by `(B)` (outside the view cone, within visible_distance) gives the
// position only. Without DistChg the velocity is kept from prediction unless
// the observation contradicts it, then it is re-estimated from the last two
// positions.
//
// Prediction per step: pos += vel, vel *= ball_decay; pos_count/vel_count
// grow. Heard ball info is taken only when it is fresher than ours.
//
// Thread-safety: none; one instance per player session.
#ifndef SS2D_SERVICE_WORLD_PERCEPTION_BALL_TRACKER_H_
#define SS2D_SERVICE_WORLD_PERCEPTION_BALL_TRACKER_H_

#include "service/params/server_param.h"
#include "service/world/world_state.h"
#include "ss2d/brain/v1/sensors.pb.h"

namespace ss2d {

class BallTracker {
 public:
  struct Options {
    // An observation farther than this (plus 10% of the distance, the
    // quantization scale) from the prediction resets the velocity.
    double reset_gate = 1.0;
    // Count given to heard information (a teammate's see of last cycle,
    // coarsely quantized): lower confidence than our own observation.
    int heard_count = 2;
  };

  BallTracker() : BallTracker(Options{}) {}
  explicit BallTracker(const Options& options) : options_(options) {}

  void Reset() { state_ = BallState{}; }

  // One simulation step without observation. `moving` is false before
  // kick-off, when the server stops everything.
  void Predict(const ServerParam& sp, bool moving);

  // `self_pos`, `face`, `self_vel` in our frame, for the see's time.
  void OnSee(const brain::v1::SeenBall& ball, const Vector2D& self_pos, double face,
             const Vector2D& self_vel, const ServerParam& sp);

  // A teammate's report (our frame) of the ball `age` steps ago.
  void OnHeard(const Vector2D& pos, const Vector2D& vel, int age, const ServerParam& sp);

  // Referee restarts put the ball at rest.
  void SetStopped() {
    state_.vel = Vector2D();
    state_.vel_count = std::min(state_.vel_count, 1);
  }

  const BallState& state() const { return state_; }

 private:
  Options options_;
  BallState state_;
  Vector2D last_seen_pos_;
  int last_seen_age_ = 1000;
};

}  // namespace ss2d

#endif  // SS2D_SERVICE_WORLD_PERCEPTION_BALL_TRACKER_H_
