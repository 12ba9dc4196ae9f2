#include "service/behavior/team/on_ball_executor.h"

#include "service/behavior/skills/go_to_point.h"

namespace ss2d {

OnBallExecution OnBallExecutor::Execute(const DecisionContext& ctx, const OnBallAction& action) {
  OnBallExecution out;
  const WorldState& w = ctx.world();
  const Vector2D goal(ctx.sp().pitch_length * 0.5, 0.0);
  dribble_.Reset();
  if (action.kind == OnBallAction::Kind::kHold) return Hold(ctx, goal);

  const Vector2D target_vel =
      Vector2D::Polar(action.first_speed, (action.target - w.ball.pos).Angle());
  std::optional<KickExecution> kick = kick_.Execute(ctx, target_vel, action.max_kicks);
  if (!kick) {
    out.body = TurnTo(ctx.body(), w.self, w.ball.pos);
    return out;
  }
  out.body = kick->kick;
  KickReport report{kick->ball_vel_after, 0, Vector2D()};
  if (action.kind == OnBallAction::Kind::kPass && kick->kicks_left == 0) {
    report.receiver = action.receiver_unum;
    report.target = action.target;
  }
  out.kick = report;
  if (action.kind == OnBallAction::Kind::kDribble && kick->kicks_left == 0) {
    DribblePlan plan;
    plan.dash_dir = action.dash_dir;
    plan.turns = action.turns;
    plan.dashes = action.dashes;
    plan.dash_power = action.dash_power;
    plan.trap_point = action.target;
    dribble_.Start(plan, w.cycle);
  }
  return out;
}

OnBallExecution OnBallExecutor::Hold(const DecisionContext& ctx, const Vector2D& face) {
  OnBallExecution out;
  const WorldState& w = ctx.world();
  kick_.Reset();
  dribble_.Reset();
  if (auto cmd = HoldBallCmd(ctx, face, hold_)) {
    out.body = *cmd;
    if (const KickCmd* k = std::get_if<KickCmd>(&out.body)) {
      const KickGeometry g{w.self.pos, w.self.body, w.ball.pos, w.ball.vel};
      out.kick = KickReport{ctx.models()
                                .kick(w.self.type_id)
                                .BallVelAfterKick(g, KickCommand{k->power, k->direction}),
                            0, Vector2D()};
    }
  } else {
    out.body = TurnTo(ctx.body(), w.self, face);
  }
  return out;
}

}  // namespace ss2d
