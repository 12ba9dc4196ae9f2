#include "service/physics/kick_model.h"

#include <algorithm>
#include <cmath>

namespace ss2d {

KickModel::KickModel(const ServerParam& sp, const PlayerType& type)
    : sp_(sp),
      type_(type),
      ball_(sp),
      kickable_area_(type.player_size + sp.ball_size + type.kickable_margin) {}

bool KickModel::Kickable(const Vector2D& player_pos, const Vector2D& ball_pos) const {
  // Player::ballKickable: distance <= kickable area.
  return player_pos.Dist(ball_pos) <= kickable_area_;
}

double KickModel::KickRate(const Vector2D& player_pos, double body,
                           const Vector2D& ball_pos) const {
  if (!Kickable(player_pos, ball_pos)) return 0.0;
  const Vector2D rel = ball_pos - player_pos;
  const double dir_diff = std::fabs(AngleDiff(rel.Angle(), body));
  const double gap = rel.Length() - type_.player_size - sp_.ball_size;
  return type_.kick_power_rate *
         (1.0 - 0.25 * dir_diff / 180.0 - 0.25 * gap / type_.kickable_margin);
}

Vector2D KickModel::KickAccel(const KickGeometry& g, const KickCommand& cmd) const {
  const double rate = KickRate(g.player_pos, g.body, g.ball_pos);
  if (rate <= 0.0) return Vector2D();
  const double power = std::clamp(cmd.power, sp_.min_power, sp_.max_power);
  const double dir = std::clamp(cmd.dir, sp_.min_moment, sp_.max_moment);
  return Vector2D::Polar(power * rate, g.body + dir);
}

Vector2D KickModel::BallVelAfterKick(const KickGeometry& g, const KickCommand& cmd) const {
  return ball_.ApplyAccel(g.ball_vel, KickAccel(g, cmd));
}

double KickModel::MaxKickNoise(const KickGeometry& g, const KickCommand& cmd) const {
  if (!Kickable(g.player_pos, g.ball_pos)) return 0.0;
  const Vector2D rel = g.ball_pos - g.player_pos;
  const double dir_diff = std::fabs(AngleDiff(rel.Angle(), g.body));
  const double gap = rel.Length() - type_.player_size - sp_.ball_size;
  const double power = std::clamp(cmd.power, sp_.min_power, sp_.max_power);
  const double pos_rate = 0.5 + 0.25 * (dir_diff / 180.0 + gap / type_.kickable_margin);
  const double speed_rate =
      0.5 + 0.5 * (g.ball_vel.Length() / (sp_.ball_speed_max * sp_.ball_decay));
  return type_.kick_rand * std::fabs(power / sp_.max_power) * (pos_rate + speed_rate);
}

std::optional<KickCommand> KickModel::KickForVelocity(const KickGeometry& g,
                                                      const Vector2D& target_vel) const {
  const double rate = KickRate(g.player_pos, g.body, g.ball_pos);
  if (rate <= 0.0) return std::nullopt;
  if (target_vel.Length() > sp_.ball_speed_max + 1e-9) return std::nullopt;
  const Vector2D accel = target_vel - g.ball_vel;
  const double a = accel.Length();
  if (a > sp_.ball_accel_max + 1e-9) return std::nullopt;
  const double power = a / rate;
  if (power > sp_.max_power + 1e-9) return std::nullopt;
  KickCommand cmd;
  cmd.power = std::min(power, sp_.max_power);
  cmd.dir = a > 0.0 ? AngleDiff(accel.Angle(), g.body) : 0.0;
  return cmd;
}

OneKickResult KickModel::BestOneKick(const KickGeometry& g, double dir) const {
  OneKickResult r;
  const double rate = KickRate(g.player_pos, g.body, g.ball_pos);
  if (rate <= 0.0) return r;
  const double max_accel = std::min(sp_.max_power * rate, sp_.ball_accel_max);
  const Vector2D u = Vector2D::Polar(1.0, dir);
  const double along = g.ball_vel.Dot(u);
  const double across = g.ball_vel.Cross(u);
  // |s u - v|^2 = s^2 - 2 s along + |v|^2 <= max_accel^2.
  const double disc = max_accel * max_accel - across * across;
  if (disc < 0.0) {
    // The ball is too fast sideways: no kick can point it along `dir`.
    return r;
  }
  double s = along + std::sqrt(disc);
  if (s <= 0.0) return r;
  s = std::min(s, sp_.ball_speed_max);
  r.speed = s;
  r.ball_vel = u * s;
  const Vector2D accel = r.ball_vel - g.ball_vel;
  r.command.power = std::min(accel.Length() / rate, sp_.max_power);
  r.command.dir = AngleDiff(accel.Angle(), g.body);
  r.possible = true;
  return r;
}

}  // namespace ss2d
