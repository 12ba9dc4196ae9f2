// BallModel: the exact, noise-free motion of the ball in rcssserver.
//
// One simulation step (S:src/object.cpp MPObject::_inc) is
//   if accel != 0: accel capped to ball_accel_max; vel += accel;
//                  vel capped to ball_speed_max   (only in such cycles)
//   pos += vel; vel *= ball_decay
// With no acceleration the motion is a geometric series, so future
// positions, travel distances and the speeds needed for them have closed
// forms. Noise (ball_rand * |vel| per step) has zero mean and is left out.
// Post collisions and player collisions are not modelled here (see
// collision.h). Immutable after construction; safe to share between threads.
#ifndef SS2D_SERVICE_PHYSICS_BALL_MODEL_H_
#define SS2D_SERVICE_PHYSICS_BALL_MODEL_H_

#include <optional>

#include "service/geom/vector2d.h"
#include "service/params/server_param.h"

namespace ss2d {

struct BallKinematics {
  Vector2D pos;
  Vector2D vel;
};

class BallModel {
 public:
  explicit BallModel(const ServerParam& sp);

  double decay() const { return decay_; }
  double speed_max() const { return speed_max_; }
  double accel_max() const { return accel_max_; }

  // The velocity after adding `accel` (the sum of this cycle's kicks and
  // tackles) with the server's caps: accel to ball_accel_max, then the
  // speed to ball_speed_max -- both only when accel is nonzero.
  Vector2D ApplyAccel(const Vector2D& vel, const Vector2D& accel) const;

  // One step: ApplyAccel, move, decay.
  BallKinematics Step(const BallKinematics& b, const Vector2D& accel = Vector2D()) const;

  // Position / velocity after `n` >= 0 free steps (no acceleration).
  Vector2D FuturePos(const Vector2D& pos, const Vector2D& vel, int n) const;
  Vector2D FutureVel(const Vector2D& vel, int n) const;

  // Distance a ball with first speed `speed` covers in `n` steps:
  // speed * (1 - decay^n) / (1 - decay).
  double TravelDistance(double speed, int n) const;
  // The limit of TravelDistance as n -> infinity: speed / (1 - decay).
  // For a first speed of 2.7 (a full kick of a still ball) this is 45 m.
  double MaxTravelDistance(double speed) const;
  // The first speed needed to cover `dist` in exactly `n` >= 1 steps
  // (may exceed ball_speed_max; the caller checks feasibility).
  double FirstSpeedForDistance(double dist, int n) const;
  // The smallest n with TravelDistance(speed, n) >= dist, or nullopt when
  // the ball stops short of `dist`.
  std::optional<int> CyclesToTravel(double dist, double speed) const;
  // The speed left after covering `dist` with first speed `speed` at the
  // end of the step where it gets there, or nullopt if it never does.
  std::optional<double> SpeedAfterTravel(double dist, double speed) const;

 private:
  double decay_;
  double speed_max_;
  double accel_max_;
};

}  // namespace ss2d

#endif  // SS2D_SERVICE_PHYSICS_BALL_MODEL_H_
