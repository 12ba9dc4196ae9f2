#include "service/behavior/skills/dribble_executor.h"

#include <cmath>

#include "service/behavior/skills/go_to_point.h"

namespace ss2d {
namespace {

// Turning stops when the body is this close to the dash direction (deg).
constexpr double kFacingTolerance = 5.0;

}  // namespace

void DribbleExecutor::Start(const DribblePlan& plan, int kick_cycle) {
  plan_ = plan;
  active_ = plan.dashes > 0 || plan.turns > 0;
  last_cycle_ = kick_cycle;
  turns_left_ = plan.turns;
  dashes_left_ = plan.dashes;
}

std::optional<BodyCmd> DribbleExecutor::Continue(const DecisionContext& ctx) {
  if (!active_) return std::nullopt;
  const WorldState& w = ctx.world();
  const bool on_time = w.cycle == last_cycle_ + 1;
  if (!on_time || ctx.kickable() || !w.play_mode.IsPlayOn() ||
      (turns_left_ == 0 && dashes_left_ == 0)) {
    active_ = false;
    return std::nullopt;
  }
  const int remaining = turns_left_ + dashes_left_;
  const InterceptResult& me = ctx.intercept().self();
  if (!me.reachable() || me.cycles > remaining + options_.max_intercept_slip) {
    active_ = false;
    return std::nullopt;
  }
  last_cycle_ = w.cycle;
  const SelfState& self = ctx.self();
  if (turns_left_ > 0 && std::fabs(AngleDiff(plan_.dash_dir, self.body)) > kFacingTolerance) {
    --turns_left_;
    return BodyCmd{TurnToAngle(ctx.body(), self, plan_.dash_dir)};
  }
  turns_left_ = 0;
  --dashes_left_;
  // Dash along the plan's direction (relative to the body; 0 once facing).
  const double dir = ctx.body().NormalizeDashDir(AngleDiff(plan_.dash_dir, self.body));
  return BodyCmd{DashCmd{plan_.dash_power, dir}};
}

}  // namespace ss2d
