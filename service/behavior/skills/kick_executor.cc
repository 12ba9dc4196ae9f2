#include "service/behavior/skills/kick_executor.h"

#include <algorithm>

namespace ss2d {

std::optional<KickExecution> KickExecutor::Execute(const DecisionContext& ctx,
                                                   const Vector2D& target_vel, int max_kicks) {
  if (!ctx.kickable()) {
    plan_.reset();
    return std::nullopt;
  }
  const WorldState& w = ctx.world();
  const int kicks_allowed = std::clamp(max_kicks > 0 ? max_kicks : options_.max_kicks, 1, 3);

  // Follow the remembered plan when the ball is where it should be.
  if (plan_ && plan_->next_cycle == w.cycle && plan_->next < plan_->kicks.size() &&
      plan_->target_vel.Dist(target_vel) <= options_.same_target_tolerance && plan_->next >= 1 &&
      plan_->ball_path.size() >= plan_->next &&
      plan_->ball_path[plan_->next - 1].Dist(w.ball.pos) <= options_.follow_pos_tolerance &&
      static_cast<int>(plan_->kicks.size()) <= kicks_allowed) {
    Memory& m = *plan_;
    const KickCommand k = m.kicks[m.next];
    KickExecution out{KickCmd{k.power, k.dir}, static_cast<int>(m.kicks.size() - m.next - 1),
                      m.reachable, m.vel_after[m.next]};
    ++m.next;
    m.next_cycle = w.cycle + 1;
    if (m.next >= m.kicks.size()) plan_.reset();
    return out;
  }

  // Re-plan from the observed state.
  const KickPlanner& planner = ctx.models().planner(w.self.type_id);
  KickPlanRequest req;
  req.self = ctx.SelfBody();
  req.ball = ctx.Ball();
  req.target_vel = target_vel;
  req.opponents = ctx.OpponentsNear(w.ball.pos, options_.opponent_radius);
  KickPlan plan;
  if (kicks_allowed == 1) {
    // One kick only: the closest velocity one kick gives.
    const KickModel& km = ctx.models().kick(w.self.type_id);
    KickGeometry g{w.self.pos, w.self.body, w.ball.pos, w.ball.vel};
    if (auto cmd = km.KickForVelocity(g, target_vel)) {
      plan.kicks.push_back(*cmd);
      plan.final_vel = target_vel;
      plan.reachable = true;
    } else {
      const OneKickResult best = km.BestOneKick(g, target_vel.Angle());
      if (!best.possible) return std::nullopt;
      plan.kicks.push_back(best.command);
      plan.final_vel = best.ball_vel;
      plan.reachable = false;
    }
  } else {
    plan = planner.Plan(req);
  }
  if (plan.kicks.empty()) return std::nullopt;

  Memory m;
  m.target_vel = target_vel;
  m.kicks = plan.kicks;
  m.ball_path = plan.ball_path;
  m.reachable = plan.reachable;
  // Velocity after each kick: intermediate kicks put the ball on the next
  // path point (vel = next - current), the last gives final_vel.
  Vector2D from = w.ball.pos;
  for (size_t i = 0; i < m.kicks.size(); ++i) {
    if (i + 1 < m.kicks.size() && i < m.ball_path.size()) {
      m.vel_after.push_back(m.ball_path[i] - from);
      from = m.ball_path[i];
    } else {
      m.vel_after.push_back(plan.final_vel);
    }
  }
  const KickCommand k = m.kicks[0];
  KickExecution out{KickCmd{k.power, k.dir}, static_cast<int>(m.kicks.size() - 1), m.reachable,
                    m.vel_after[0]};
  m.next = 1;
  m.next_cycle = w.cycle + 1;
  if (m.kicks.size() > 1) {
    plan_ = std::move(m);
  } else {
    plan_.reset();
  }
  return out;
}

}  // namespace ss2d
