#include "service/chain/first_step.h"

namespace ss2d::chain {
namespace {

// Opponents closer than this to the kicker are kept away from the ball
// between kicks of a multi-kick plan (metres).
constexpr double kPlannerOpponentRadius = 5.0;

}  // namespace

void PlanFirstStep(const ChainModels& models, const PredictState& root, CooperativeAction* action) {
  if (action->kind == ActionKind::kHold || !root.exact) return;
  const PlayerSnap* kicker = root.FindTeammate(action->kicker_unum);
  if (kicker == nullptr) return;
  const TypeModels& tm = models.type(kicker->type_id);
  const double dir = action->BallDir();
  const Vector2D target_vel = Vector2D::Polar(action->first_ball_speed, dir);
  const KickGeometry g{kicker->pos, kicker->body, root.ball_pos, root.ball_vel};

  if (const std::optional<KickCommand> one = tm.kick.KickForVelocity(g, target_vel)) {
    action->first_step.type = FirstStep::Type::kKick;
    action->first_step.kick = *one;
    action->kick_count = 1;
    return;
  }
  KickPlanRequest req;
  req.self = {kicker->pos, kicker->vel, kicker->body};
  req.ball = {root.ball_pos, root.ball_vel};
  req.target_vel = target_vel;
  for (int i = 0; i < root.num_opponents; ++i) {
    const Vector2D& p = root.opponents[static_cast<size_t>(i)].pos;
    if (p.Dist(kicker->pos) < kPlannerOpponentRadius) req.opponents.push_back(p);
  }
  const KickPlan plan = tm.planner.Plan(req);
  if (plan.reachable && !plan.kicks.empty()) {
    action->first_step.type = FirstStep::Type::kKick;
    action->first_step.kick = plan.kicks.front();
    action->kick_count = static_cast<int>(plan.kicks.size());
    return;
  }
  const OneKickResult best = tm.kick.BestOneKick(g, dir);
  if (best.possible) {
    action->first_step.type = FirstStep::Type::kKick;
    action->first_step.kick = best.command;
  }
}

}  // namespace ss2d::chain
