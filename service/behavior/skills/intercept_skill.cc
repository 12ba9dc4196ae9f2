#include "service/behavior/skills/intercept_skill.h"

#include <algorithm>
#include <cmath>

#include "service/behavior/skills/go_to_point.h"

namespace ss2d {
namespace {

// Ball resting point look-ahead (cycles; 0.94^60 ~ 2 %).
constexpr int kRestCycles = 60;

}  // namespace

Vector2D InterceptPoint(const DecisionContext& ctx) {
  const InterceptResult& r = ctx.intercept().self();
  if (r.reachable()) return r.ball_pos;
  return ctx.models().ball().FuturePos(ctx.ball().pos, ctx.ball().vel, kRestCycles);
}

BodyCmd InterceptCmd(const DecisionContext& ctx, const InterceptSkillOptions& options) {
  const SelfState& self = ctx.self();
  const PlayerModel& model = ctx.body();
  const InterceptResult& r = ctx.intercept().self();
  const Vector2D target = InterceptPoint(ctx);

  if (!r.reachable()) {
    GoToPointOptions go;
    go.dist_thr = 0.5;
    go.max_power = options.max_power;
    if (auto cmd = GoToPoint(model, self, target, go)) return *cmd;
    return TurnTo(model, self, target);
  }

  const Vector2D next = self.pos + self.vel;
  const Vector2D rel = target - next;
  if (r.turn_cycles > 0) {
    const double face = r.back_dash ? rel.Angle() + 180.0 : rel.Angle();
    const double off = AngleDiff(face, self.body);
    if (!r.back_dash && options.small_turn_dash_angle > 0.0 &&
        std::fabs(off) <= options.small_turn_dash_angle &&
        rel.Length() > ctx.type().kickable_area) {
      return DashCmd{options.max_power, off};
    }
    return TurnToAngle(model, self, face);
  }
  if (r.dash_cycles == 0) {
    // The ball comes to us: use the cycle to face forward.
    if (options.face_goal_while_waiting) {
      return TurnTo(model, self, Vector2D(ctx.sp().pitch_length * 0.5, 0.0));
    }
    return TurnCmd{0.0};
  }
  // Dash: just enough to be at the control radius of the point when the
  // estimate has a single dash left; full power otherwise.
  const double r_ctrl = std::max(0.0, ctx.type().kickable_area - 0.3);
  // The estimate's dash direction: forward, backward, or at an angle to the
  // body without turning (InterceptEstimator::Options::allow_angled_dash).
  const double dir = r.back_dash ? 180.0 : r.dash_dir;
  const double rate = model.DashDirRate(dir);
  const double per_power = ctx.type().dash_power_rate * std::max(self.effort, 1e-3) * rate;
  double power = options.max_power;
  if (r.dash_cycles == 1) {
    const double need = std::max(0.0, rel.Length() - r_ctrl);
    power = std::min(power, need / std::max(per_power, 1e-6));
  }
  return DashCmd{std::clamp(power, 0.0, ctx.sp().max_dash_power), dir};
}

}  // namespace ss2d
