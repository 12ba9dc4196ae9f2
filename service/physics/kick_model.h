// KickModel: what one (kick power dir) does to the ball, for one player
// type, noise-free (S:src/player.cpp Player::kick).
//
//   dir_diff = |direction of the ball relative to the body| (degrees)
//   gap      = |ball - player| - player_size - ball_size
//   rate     = kick_power_rate * (1 - 0.25 dir_diff/180 - 0.25 gap/kickable_margin)
//   accel    = polar(power * rate, body + dir)
// The kick is legal only when |ball - player| <= kickable_area. The ball's
// new velocity is then BallModel::ApplyAccel(vel, accel) (accel and speed
// caps). The zero-mean kick noise has radius at most
//   kick_rand * power/max_power * (pos_rate + speed_rate)
// (MaxKickNoise), which the replay tests use as a tolerance.
// Immutable after construction; safe to share between threads.
#ifndef SS2D_SERVICE_PHYSICS_KICK_MODEL_H_
#define SS2D_SERVICE_PHYSICS_KICK_MODEL_H_

#include <optional>

#include "service/geom/vector2d.h"
#include "service/params/player_type.h"
#include "service/params/server_param.h"
#include "service/physics/ball_model.h"

namespace ss2d {

// A kick command as sent to the server: power in [min_power, max_power],
// dir relative to the body in degrees.
struct KickCommand {
  double power = 0.0;
  double dir = 0.0;
};

// The positions a kick depends on.
struct KickGeometry {
  Vector2D player_pos;
  double body = 0.0;  // degrees
  Vector2D ball_pos;
  Vector2D ball_vel;
};

// The best one-kick result toward a direction.
struct OneKickResult {
  bool possible = false;  // false when the ball is not kickable
  double speed = 0.0;     // resulting ball speed along the direction
  Vector2D ball_vel;      // the resulting velocity (speed * unit)
  KickCommand command;
};

class KickModel {
 public:
  KickModel(const ServerParam& sp, const PlayerType& type);

  const BallModel& ball() const { return ball_; }
  double kickable_area() const { return kickable_area_; }

  bool Kickable(const Vector2D& player_pos, const Vector2D& ball_pos) const;
  // The effective kick power rate for the ball at `ball_pos`; 0 when the
  // ball is not kickable. The rate falls with the ball's distance and with
  // its angle off the body.
  double KickRate(const Vector2D& player_pos, double body, const Vector2D& ball_pos) const;
  // The acceleration (before the accel cap) of `cmd`; zero if not kickable.
  Vector2D KickAccel(const KickGeometry& g, const KickCommand& cmd) const;
  // The ball velocity right after the kick (caps applied, before the move).
  Vector2D BallVelAfterKick(const KickGeometry& g, const KickCommand& cmd) const;
  // The radius bound of the kick noise vector for `cmd`.
  double MaxKickNoise(const KickGeometry& g, const KickCommand& cmd) const;

  // The kick command that produces ball velocity `target_vel` right after
  // the kick, or nullopt if it needs more than max power or accel, or the
  // target exceeds ball_speed_max, or the ball is not kickable.
  std::optional<KickCommand> KickForVelocity(const KickGeometry& g,
                                             const Vector2D& target_vel) const;
  // The fastest ball velocity reachable in one kick along global direction
  // `dir` (degrees): the largest s with |s u - v| <= max accel and
  // s <= ball_speed_max.
  OneKickResult BestOneKick(const KickGeometry& g, double dir) const;

 private:
  ServerParam sp_;
  PlayerType type_;
  BallModel ball_;
  double kickable_area_;
};

}  // namespace ss2d

#endif  // SS2D_SERVICE_PHYSICS_KICK_MODEL_H_
