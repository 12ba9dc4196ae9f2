#include "service/behavior/skills/go_to_point.h"

#include <algorithm>
#include <cmath>

namespace ss2d {

TurnCmd TurnToAngle(const PlayerModel& model, const SelfState& self, double dir_deg) {
  const double diff = AngleDiff(dir_deg, self.body);
  return TurnCmd{model.MomentForTurn(diff, self.vel.Length())};
}

TurnCmd TurnTo(const PlayerModel& model, const SelfState& self, const Vector2D& target) {
  const Vector2D next = self.pos + self.vel;
  return TurnToAngle(model, self, (target - next).Angle());
}

double BodyAfter(const PlayerModel& model, const SelfState& self, const BodyCmd& cmd) {
  if (const TurnCmd* t = std::get_if<TurnCmd>(&cmd)) {
    return NormalizeAngle(self.body + model.ActualTurn(t->moment, self.vel.Length()));
  }
  return self.body;
}

std::optional<BodyCmd> GoToPoint(const PlayerModel& model, const SelfState& self,
                                 const Vector2D& target, const GoToPointOptions& options) {
  const ServerParam& sp = model.server();
  const PlayerType& type = model.type();
  const Vector2D next = self.pos + self.vel;  // where inertia takes us
  const Vector2D rel = target - next;
  const double dist = rel.Length();
  if (dist < options.dist_thr) return std::nullopt;

  const double diff = AngleDiff(rel.Angle(), self.body);
  const double circle = RadToDeg(std::asin(std::min(1.0, options.dist_thr / dist)));
  const double effort = std::max(self.effort, 1e-3);
  const double max_power = std::clamp(options.max_power, 0.0, sp.max_dash_power);

  // The power that covers `d` metres this cycle along a direction with
  // factor `dir_rate`, capped at max_power.
  auto power_for = [&](double d, double dir_rate) {
    const double per_power = type.dash_power_rate * effort * std::max(dir_rate, 1e-3);
    return std::clamp(d / per_power, 0.0, max_power);
  };

  if (std::fabs(diff) <= std::max(options.angle_thr, circle)) {
    const double along = std::max(0.0, dist - options.dist_thr * 0.5);
    return BodyCmd{DashCmd{power_for(along, 1.0), 0.0}};
  }
  if (dist <= options.back_dash_dist && std::fabs(diff) >= 180.0 - options.back_angle) {
    const double dir = model.NormalizeDashDir(180.0);
    return BodyCmd{DashCmd{power_for(dist, model.DashDirRate(dir)), dir}};
  }
  if (dist <= options.omni_dash_dist) {
    const double dir = model.NormalizeDashDir(diff);
    return BodyCmd{DashCmd{power_for(dist, model.DashDirRate(dir)), dir}};
  }
  if (dist <= options.wide_omni_dash_dist) {
    const double dir = model.NormalizeDashDir(diff);
    const double rate = model.DashDirRate(dir);
    if (rate >= options.wide_omni_min_rate) return BodyCmd{DashCmd{power_for(dist, rate), dir}};
  }
  return BodyCmd{TurnToAngle(model, self, rel.Angle())};
}

}  // namespace ss2d
