#include "service/physics/ball_model.h"

#include <cmath>

namespace ss2d {

BallModel::BallModel(const ServerParam& sp)
    : decay_(sp.ball_decay), speed_max_(sp.ball_speed_max), accel_max_(sp.ball_accel_max) {}

Vector2D BallModel::ApplyAccel(const Vector2D& vel, const Vector2D& accel) const {
  // S:src/object.cpp MPObject::_inc, the `if (M_accel.x || M_accel.y)` block.
  if (accel.x == 0.0 && accel.y == 0.0) return vel;
  Vector2D a = accel;
  const double a_len = a.Length();
  if (a_len > accel_max_) a *= accel_max_ / a_len;
  Vector2D v = vel + a;
  const double v_len = v.Length();
  if (v_len > speed_max_) v *= speed_max_ / v_len;
  return v;
}

BallKinematics BallModel::Step(const BallKinematics& b, const Vector2D& accel) const {
  const Vector2D v = ApplyAccel(b.vel, accel);
  return {b.pos + v, v * decay_};
}

Vector2D BallModel::FuturePos(const Vector2D& pos, const Vector2D& vel, int n) const {
  if (n <= 0) return pos;
  return pos + vel * ((1.0 - std::pow(decay_, n)) / (1.0 - decay_));
}

Vector2D BallModel::FutureVel(const Vector2D& vel, int n) const {
  if (n <= 0) return vel;
  return vel * std::pow(decay_, n);
}

double BallModel::TravelDistance(double speed, int n) const {
  if (n <= 0) return 0.0;
  return speed * (1.0 - std::pow(decay_, n)) / (1.0 - decay_);
}

double BallModel::MaxTravelDistance(double speed) const { return speed / (1.0 - decay_); }

double BallModel::FirstSpeedForDistance(double dist, int n) const {
  if (n <= 0) return dist > 0.0 ? HUGE_VAL : 0.0;
  return dist * (1.0 - decay_) / (1.0 - std::pow(decay_, n));
}

std::optional<int> BallModel::CyclesToTravel(double dist, double speed) const {
  if (dist <= 0.0) return 0;
  if (speed <= 0.0) return std::nullopt;
  // speed * (1 - d^n) / (1 - d) >= dist  <=>  d^n <= 1 - dist * (1 - d) / speed.
  const double rest = 1.0 - dist * (1.0 - decay_) / speed;
  if (rest <= 0.0) return std::nullopt;
  int n = static_cast<int>(std::ceil(std::log(rest) / std::log(decay_) - 1e-9));
  if (n < 1) n = 1;
  // Guard the rounding at the boundary.
  while (TravelDistance(speed, n) < dist - 1e-12) ++n;
  while (n > 1 && TravelDistance(speed, n - 1) >= dist - 1e-12) --n;
  return n;
}

std::optional<double> BallModel::SpeedAfterTravel(double dist, double speed) const {
  const std::optional<int> n = CyclesToTravel(dist, speed);
  if (!n) return std::nullopt;
  return speed * std::pow(decay_, *n);
}

}  // namespace ss2d
