#include "service/behavior/basic_skills.h"

#include <algorithm>
#include <cmath>

namespace ss2d {

TurnCmd TurnBodyTo(const SelfState& self, const PlayerType& type, const ServerParam& sp,
                   const Vector2D& target) {
  const Vector2D next = self.pos + self.vel;
  const double diff = AngleDiff((target - next).Angle(), self.body);
  const double moment = diff * (1.0 + type.inertia_moment * self.vel.Length());
  return TurnCmd{std::clamp(moment, sp.min_moment, sp.max_moment)};
}

std::optional<BodyCmd> GoToPoint(const SelfState& self, const PlayerType& type,
                                 const ServerParam& sp, const Vector2D& target,
                                 const GoToOptions& options) {
  const Vector2D next = self.pos + self.vel;  // where inertia takes us
  const Vector2D rel = target - next;
  const double dist = rel.Length();
  if (target.Dist(self.pos) < options.dist_thr || dist < options.dist_thr) return std::nullopt;

  const double diff = AngleDiff(rel.Angle(), self.body);
  // Widen the angle threshold near the target: the arrival circle subtends
  // asin(dist_thr / dist).
  const double circle_angle = RadToDeg(std::asin(std::min(1.0, options.dist_thr / dist)));
  if (std::fabs(diff) > std::max(options.angle_thr, circle_angle)) {
    return BodyCmd{TurnBodyTo(self, type, sp, target)};
  }

  // Power: no more than needed to reach the target this cycle, and only
  // what recovers when stamina is low.
  const double effort = std::max(self.effort, 1e-3);
  const double accel_per_power = type.dash_power_rate * effort;
  double power = options.dash_power;
  const double speed_along = self.vel.Dot(rel) / dist;
  const double needed = std::max(0.0, dist - speed_along);
  power = std::min(power, needed / accel_per_power);
  if (self.stamina < sp.stamina_max * options.min_stamina_share) {
    power = std::min(power, type.stamina_inc_max * self.recovery);
  }
  power = std::clamp(power, sp.min_dash_power, sp.max_dash_power);
  return BodyCmd{DashCmd{power, 0.0}};
}

double KickPowerFactor(const SelfState& self, const PlayerType& type, const ServerParam& sp,
                       const Vector2D& ball) {
  const Vector2D rel = ball - self.pos;
  const double dist = rel.Length();
  if (dist > type.kickable_area) return 0.0;
  const double dir_diff = std::fabs(AngleDiff(rel.Angle(), self.body));
  const double gap = std::max(0.0, dist - type.player_size - sp.ball_size);
  const double rate = 1.0 - 0.25 * dir_diff / 180.0 - 0.25 * gap / type.kickable_margin;
  return type.kick_power_rate * std::max(0.0, rate);
}

std::optional<KickCmd> KickTo(const SelfState& self, const PlayerType& type, const ServerParam& sp,
                              const BallState& ball, const Vector2D& target, double speed) {
  const double factor = KickPowerFactor(self, type, sp, ball.pos);
  if (factor <= 0.0) return std::nullopt;
  const double max_accel = std::min(sp.max_power * factor, sp.ball_accel_max);
  const Vector2D u = (target - ball.pos).WithLength(1.0);
  const Vector2D v = ball.vel;
  speed = std::min(speed, sp.ball_speed_max);

  // The fastest speed s along u reachable with |s*u - v| <= max_accel.
  const double uv = u.Dot(v);
  const double disc = uv * uv - v.SquaredLength() + max_accel * max_accel;
  Vector2D accel;
  if (disc >= 0.0) {
    const double s_max = uv + std::sqrt(disc);
    const double s = std::max(0.0, std::min(speed, s_max));
    accel = u * s - v;
  } else {
    // The ball is too fast to redirect: push as hard as possible along u.
    accel = u * max_accel;
  }
  const double power = std::clamp(accel.Length() / factor, 0.0, sp.max_power);
  const double dir = AngleDiff(accel.Angle(), self.body);
  return KickCmd{power, dir};
}

double PassSpeed(double dist, double end_speed, const ServerParam& sp) {
  return std::min(sp.ball_speed_max, end_speed + std::max(0.0, dist) * (1.0 - sp.ball_decay));
}

double NeckToPoint(const SelfState& self, const ServerParam& sp, const Vector2D& point,
                   double body_turn) {
  const double body_next = self.body + body_turn;
  const double wanted = AngleDiff((point - (self.pos + self.vel)).Angle(), body_next);
  const double neck = std::clamp(wanted, sp.min_neck_angle, sp.max_neck_angle);
  return std::clamp(neck - self.neck, sp.min_neck_moment, sp.max_neck_moment);
}

}  // namespace ss2d
