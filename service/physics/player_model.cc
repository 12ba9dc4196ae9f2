#include "service/physics/player_model.h"

#include <algorithm>
#include <cmath>

namespace ss2d {

PlayerModel::PlayerModel(const ServerParam& sp, const PlayerType& type) : sp_(sp), type_(type) {}

double PlayerModel::NormalizeDashPower(double power) const {
  return std::clamp(power, sp_.min_dash_power, sp_.max_dash_power);
}

double PlayerModel::NormalizeDashDir(double dir) const {
  // S:src/leg.cpp normalize_dash_angle.
  double d = std::clamp(dir, sp_.min_dash_angle, sp_.max_dash_angle);
  if (sp_.dash_angle_step >= 1e-10) d = sp_.dash_angle_step * std::rint(d / sp_.dash_angle_step);
  return d;
}

double PlayerModel::DashDirRate(double dir) const {
  // S:src/leg.cpp Leg::calcDashAccel.
  const double a = std::fabs(dir);
  const double rate = a > 90.0 ? sp_.back_dash_rate - (sp_.back_dash_rate - sp_.side_dash_rate) *
                                                          (1.0 - (a - 90.0) / 90.0)
                               : sp_.side_dash_rate + (1.0 - sp_.side_dash_rate) * (1.0 - a / 90.0);
  return std::clamp(rate, 0.0, 1.0);
}

double PlayerModel::DashStaminaCost(double power) const {
  // Player::applyDashEffect: each leg consumes p/2 (forward) or |p| (back).
  return power < 0.0 ? -2.0 * power : power;
}

DashEffect PlayerModel::Dash(double body, double power, double dir, const StaminaState& st) const {
  DashEffect e;
  const double p = NormalizeDashPower(power);
  const double d = NormalizeDashDir(dir);
  const double cost = DashStaminaCost(p);
  if (cost < 1e-5) return e;  // "no dash effect"
  e.consumed = std::min(cost, st.stamina + type_.extra_stamina);
  // calcDashAccel: power = consumed (forward) or -consumed / 2 (backward).
  e.power = p < 0.0 ? -e.consumed / 2.0 : e.consumed;
  const double mag = std::fabs(st.effort * e.power * DashDirRate(d) * type_.dash_power_rate);
  e.accel = Vector2D::Polar(mag, body + d);
  if (e.power < 0.0) e.accel = -e.accel;
  return e;
}

Vector2D PlayerModel::DashAccel(double body, double power, double dir, double effort) const {
  StaminaState st;
  st.stamina = 1e9;
  st.effort = effort;
  return Dash(body, power, dir, st).accel;
}

double PlayerModel::MaxDashAccel(double effort) const {
  return std::min(sp_.max_dash_power * type_.dash_power_rate * effort, sp_.player_accel_max);
}

double PlayerModel::ActualTurn(double moment, double speed) const {
  const double m = std::clamp(moment, sp_.min_moment, sp_.max_moment);
  return m / (1.0 + type_.inertia_moment * speed);
}

double PlayerModel::MomentForTurn(double angle, double speed) const {
  return std::clamp(angle * (1.0 + type_.inertia_moment * speed), sp_.min_moment, sp_.max_moment);
}

int PlayerModel::TurnCycles(double angle, double speed) const {
  double rest = std::fabs(angle);
  int n = 0;
  while (rest > 1e-9 && n < 50) {
    rest -= MaxTurn(speed);
    speed *= type_.player_decay;
    ++n;
  }
  return n;
}

Vector2D PlayerModel::ApplyAccel(const Vector2D& vel, const Vector2D& accel) const {
  // S:src/object.cpp MPObject::_inc; Player::maxAccel / maxSpeed.
  if (accel.x == 0.0 && accel.y == 0.0) return vel;
  Vector2D a = accel;
  const double a_len = a.Length();
  if (a_len > sp_.player_accel_max) a *= sp_.player_accel_max / a_len;
  Vector2D v = vel + a;
  const double v_len = v.Length();
  if (v_len > type_.player_speed_max) v *= type_.player_speed_max / v_len;
  return v;
}

BodyKinematics PlayerModel::Step(const BodyKinematics& b, const Vector2D& accel) const {
  const Vector2D v = ApplyAccel(b.vel, accel);
  return {b.pos + v, v * type_.player_decay, b.body};
}

BodyKinematics PlayerModel::StepDash(const BodyKinematics& b, double power, double dir,
                                     double effort) const {
  return Step(b, DashAccel(b.body, power, dir, effort));
}

BodyKinematics PlayerModel::StepTurn(const BodyKinematics& b, double moment) const {
  // The turn uses the speed when the command arrives (Player::turn).
  BodyKinematics n = Step(b);
  n.body = NormalizeAngle(b.body + ActualTurn(moment, b.vel.Length()));
  return n;
}

Vector2D PlayerModel::InertiaPos(const Vector2D& pos, const Vector2D& vel, int n) const {
  if (n <= 0) return pos;
  const double d = type_.player_decay;
  return pos + vel * ((1.0 - std::pow(d, n)) / (1.0 - d));
}

Vector2D PlayerModel::InertiaFinalPos(const Vector2D& pos, const Vector2D& vel) const {
  return pos + vel / (1.0 - type_.player_decay);
}

StaminaState PlayerModel::UpdateStamina(const StaminaState& in) const {
  // S:src/player.cpp Player::updateStamina.
  StaminaState st = in;
  if (st.stamina <= sp_.recover_dec_thr * sp_.stamina_max) {
    if (st.recovery > sp_.recover_min) st.recovery -= sp_.recover_dec;
    if (st.recovery < sp_.recover_min) st.recovery = sp_.recover_min;
  }
  if (st.stamina <= sp_.effort_dec_thr * sp_.stamina_max) {
    if (st.effort > type_.effort_min) st.effort -= sp_.effort_dec;
    if (st.effort < type_.effort_min) st.effort = type_.effort_min;
  }
  if (st.stamina >= sp_.effort_inc_thr * sp_.stamina_max) {
    if (st.effort < type_.effort_max) {
      st.effort += sp_.effort_inc;
      if (st.effort > type_.effort_max) st.effort = type_.effort_max;
    }
  }
  double inc = std::min(st.recovery * type_.stamina_inc_max, sp_.stamina_max - st.stamina);
  if (sp_.stamina_capacity >= 0.0 && inc > st.capacity) inc = st.capacity;
  st.stamina = std::min(st.stamina + inc, sp_.stamina_max);
  if (sp_.stamina_capacity >= 0.0) st.capacity = std::max(0.0, st.capacity - inc);
  return st;
}

StaminaState PlayerModel::StepStaminaDash(const StaminaState& in, double power) const {
  StaminaState st = in;
  const DashEffect e = Dash(0.0, power, 0.0, st);
  st.stamina = std::max(0.0, st.stamina - e.consumed);
  return UpdateStamina(st);
}

}  // namespace ss2d
