// PlayerModel: the exact, noise-free body motion and stamina of one player
// type in rcssserver (dash, turn, inertia, stamina/effort/recovery).
//
// Sources:
//   dash      S:src/leg.cpp Leg::calcDashAccel, S:src/player.cpp
//             Player::applyDashEffect (both legs get the same command).
//   turn      S:src/player.cpp Player::turn.
//   motion    S:src/object.cpp MPObject::_inc (accel cap player_accel_max,
//             speed cap player_speed_max of the type, both only in cycles
//             with nonzero acceleration; then pos += vel, vel *= decay).
//   stamina   S:src/player.cpp Player::updateStamina.
// The noise terms (player_rand on velocity and turn) have zero mean and are
// left out; slowness_on_top_* is assumed 1 (the default).
// Immutable after construction; safe to share between threads.
#ifndef SS2D_SERVICE_PHYSICS_PLAYER_MODEL_H_
#define SS2D_SERVICE_PHYSICS_PLAYER_MODEL_H_

#include "service/geom/vector2d.h"
#include "service/params/player_type.h"
#include "service/params/server_param.h"

namespace ss2d {

// The moving part of a player: global (or our-frame) position, velocity and
// body direction in degrees.
struct BodyKinematics {
  Vector2D pos;
  Vector2D vel;
  double body = 0.0;
};

struct StaminaState {
  double stamina = 8000.0;
  double effort = 1.0;
  double recovery = 1.0;
  double capacity = 130600.0;
};

// What a dash does to the player's stamina and how strong it really is.
struct DashEffect {
  Vector2D accel;         // before the accel cap (applied in the step)
  double consumed = 0.0;  // stamina used
  double power = 0.0;     // the effective (clamped, stamina-limited) power
};

class PlayerModel {
 public:
  PlayerModel(const ServerParam& sp, const PlayerType& type);

  const PlayerType& type() const { return type_; }
  const ServerParam& server() const { return sp_; }

  // --- dash ---------------------------------------------------------------
  // The server's dash argument normalisation: power clamped to
  // [min_dash_power, max_dash_power]; dir clamped to [min, max]_dash_angle
  // and rounded to dash_angle_step.
  double NormalizeDashPower(double power) const;
  double NormalizeDashDir(double dir) const;
  // The direction factor of a dash `dir` degrees off the body:
  // 1.0 at 0, side_dash_rate (0.4) at 90, back_dash_rate (0.7) at 180.
  double DashDirRate(double dir) const;
  // Stamina a dash of (normalized) `power` costs before the stamina cap:
  // power for power >= 0, 2 * |power| for a negative (backward) power.
  double DashStaminaCost(double power) const;
  // The full effect of (dash power dir) from body direction `body` with the
  // given stamina state: accel = effort * power * dir_rate * dpr, along
  // body + dir (reversed for negative power); the power shrinks when the
  // cost exceeds stamina + extra_stamina.
  DashEffect Dash(double body, double power, double dir, const StaminaState& st) const;
  // Shortcut with unlimited stamina and the given effort.
  Vector2D DashAccel(double body, double power, double dir, double effort) const;
  // The largest acceleration a full forward dash gives at `effort`.
  double MaxDashAccel(double effort) const;

  // --- turn ---------------------------------------------------------------
  // The body rotation (degrees) a (turn moment) gives at speed `speed`:
  // clamp(moment) / (1 + inertia_moment * speed).
  double ActualTurn(double moment, double speed) const;
  // The largest rotation one turn gives at `speed`.
  double MaxTurn(double speed) const { return ActualTurn(sp_.max_moment, speed); }
  // The moment that rotates by `angle` degrees at `speed`; clamped to the
  // moment range, so |ActualTurn(result)| may fall short of |angle|.
  double MomentForTurn(double angle, double speed) const;
  // Turns needed to rotate by |angle| degrees when starting at speed
  // `speed` and not dashing in between (the speed decays each cycle).
  int TurnCycles(double angle, double speed) const;

  // --- motion -------------------------------------------------------------
  // The velocity after adding `accel` with the accel and speed caps.
  Vector2D ApplyAccel(const Vector2D& vel, const Vector2D& accel) const;
  // One step with `accel` (zero for turns and kicks): caps, move, decay.
  BodyKinematics Step(const BodyKinematics& b, const Vector2D& accel = Vector2D()) const;
  // A dash step at `effort`, unlimited stamina.
  BodyKinematics StepDash(const BodyKinematics& b, double power, double dir, double effort) const;
  // A turn step (the body turns, the player drifts).
  BodyKinematics StepTurn(const BodyKinematics& b, double moment) const;
  // Position after `n` steps of pure drift, and the drift's end point.
  Vector2D InertiaPos(const Vector2D& pos, const Vector2D& vel, int n) const;
  Vector2D InertiaFinalPos(const Vector2D& pos, const Vector2D& vel) const;

  // --- stamina ------------------------------------------------------------
  // The end-of-step update (Player::updateStamina): recovery and effort
  // decrease below the thresholds, effort increases above effort_inc_thr,
  // then stamina += min(recovery * stamina_inc_max, stamina_max - stamina,
  // capacity) and capacity -= that.
  StaminaState UpdateStamina(const StaminaState& st) const;
  // One whole cycle with a dash of `power`: consume, then update.
  StaminaState StepStaminaDash(const StaminaState& st, double power) const;

 private:
  ServerParam sp_;
  PlayerType type_;
};

}  // namespace ss2d

#endif  // SS2D_SERVICE_PHYSICS_PLAYER_MODEL_H_
