#include "service/behavior/team/goalie.h"

#include <algorithm>
#include <cmath>

#include "service/behavior/skills/go_to_point.h"
#include "service/behavior/skills/intercept_skill.h"
#include "service/physics/tackle_and_catch.h"

namespace ss2d {
namespace {

bool InOurPenaltyArea(const Vector2D& p, const ServerParam& sp, double margin) {
  const double half_l = sp.pitch_length * 0.5;
  return p.x <= -half_l + sp.penalty_area_length - margin && p.x >= -half_l - 1.0 &&
         std::fabs(p.y) <= sp.penalty_area_width * 0.5 - margin;
}

}  // namespace

Vector2D Goalie::GuardSpot(const Vector2D& ball, const ServerParam& sp) const {
  const double goal_x = -sp.pitch_length * 0.5;
  const double post = sp.goal_width * 0.5;
  // The bisector of the angle post1--ball--post2 meets the goal line at the
  // point dividing the mouth in the ratio of the ball's post distances.
  const double d_low = ball.Dist(Vector2D(goal_x, -post));
  const double d_high = ball.Dist(Vector2D(goal_x, post));
  const double t = d_low + d_high > 0.0 ? d_low / (d_low + d_high) : 0.5;
  const Vector2D goal(goal_x, -post + 2.0 * post * t);
  const Vector2D to_ball = ball - goal;
  const double d = std::clamp(to_ball.Length() * options_.guard_share, options_.min_guard_dist,
                              options_.max_guard_dist);
  Vector2D p = goal + (to_ball.Length() > 0.0 ? to_ball : Vector2D(1.0, 0.0)).WithLength(d);
  p.x = std::max(p.x, goal.x + 0.8);
  p.y = std::clamp(p.y, -sp.goal_width * 0.5, sp.goal_width * 0.5);
  return p;
}

bool Goalie::ShotOnGoal(const DecisionContext& ctx) const {
  const WorldState& w = ctx.world();
  const ServerParam& sp = ctx.sp();
  const double goal_x = -sp.pitch_length * 0.5;
  if (w.ball.vel.x >= -0.1) return false;
  Vector2D pos = w.ball.pos;
  Vector2D vel = w.ball.vel;
  for (int i = 0; i < options_.shot_horizon; ++i) {
    const Vector2D next = pos + vel;
    if (next.x <= goal_x) {
      const double f = (pos.x - goal_x) / std::max(1e-9, pos.x - next.x);
      const double y = pos.y + (next.y - pos.y) * f;
      return std::fabs(y) <= sp.goal_width * 0.5 + options_.shot_post_margin;
    }
    pos = next;
    vel = vel * ctx.models().ball().decay();
  }
  return false;
}

std::optional<CatchCmd> Goalie::CatchNow(const DecisionContext& ctx,
                                         bool teammate_kicked_last) const {
  const WorldState& w = ctx.world();
  const ServerParam& sp = ctx.sp();
  if (!w.play_mode.CatchAllowed() || teammate_kicked_last) return std::nullopt;
  if (w.cycle - last_catch_attempt_ < sp.catch_ban_cycle && w.cycle >= last_catch_attempt_) {
    return std::nullopt;
  }
  if (!InOurPenaltyArea(w.ball.pos, sp, options_.catch_area_margin)) return std::nullopt;
  const BestCatch best = BestCatchDirection(sp, ctx.type(), w.self.pos, w.self.body, w.ball.pos);
  if (best.probability < options_.min_catch_probability) return std::nullopt;
  return CatchCmd{best.dir};
}

BodyCmd Goalie::Decide(const DecisionContext& ctx, int elapsed, bool teammate_kicked_last,
                       OnBallPlanner& planner, OnBallExecutor& executor,
                       const StaminaPolicy& stamina, std::optional<KickReport>* kick) {
  const WorldState& w = ctx.world();
  const ServerParam& sp = ctx.sp();
  const SelfState& self = w.self;
  const PlayMode& mode = w.play_mode;

  // After our catch: move once, wait, kick.
  const bool our_free_kick =
      (mode.mode == GameMode::kFreeKick || mode.mode == GameMode::kGoalieCatch) &&
      mode.side == ModeSide::kOurs;
  if (our_free_kick && ctx.kickable() && InOurPenaltyArea(self.pos, sp, -1.0)) {
    if (elapsed <= 1 && w.cycle != last_move_cycle_ && last_move_cycle_ < w.cycle - 5) {
      // The side with fewer opponents within 25 m.
      int up = 0, down = 0;
      for (const PlayerState& o : w.opponents) {
        if (o.pos.Dist(self.pos) > 25.0) continue;
        (o.pos.y < 0.0 ? up : down) += 1;
      }
      const double y = (up <= down ? -1.0 : 1.0) * options_.after_catch_y;
      last_move_cycle_ = w.cycle;
      return MoveCmd{Vector2D(options_.after_catch_x, y)};
    }
    if (elapsed < options_.after_catch_wait_cycles) {
      return TurnTo(ctx.body(), self, Vector2D(0.0, 0.0));
    }
    OnBallRequest req;
    req.set_play = true;
    const OnBallAction a = planner.Plan(ctx, req);
    OnBallExecution ex = executor.Execute(ctx, a);
    *kick = ex.kick;
    return ex.body;
  }

  if (auto c = CatchNow(ctx, teammate_kicked_last)) {
    last_catch_attempt_ = w.cycle;
    return *c;
  }

  if (ctx.kickable() && mode.KickAllowed() && !mode.IsTheirSetPlay()) {
    OnBallRequest req;
    req.set_play = !mode.IsPlayOn();
    const OnBallAction a = planner.Plan(ctx, req);
    OnBallExecution ex = executor.Execute(ctx, a);
    *kick = ex.kick;
    return ex.body;
  }

  // Our goal kick: fetch the ball.
  if (mode.IsOurSetPlay() && InOurPenaltyArea(w.ball.pos, sp, 0.0)) {
    GoToPointOptions go;
    go.dist_thr = 0.5;
    if (auto cmd = GoToPoint(ctx.body(), self, w.ball.pos, go)) return *cmd;
    return TurnTo(ctx.body(), self, w.ball.pos);
  }

  if (mode.IsPlayOn()) {
    const InterceptResult& me = ctx.intercept().self();
    const bool first = me.reachable() && me.cycles <= ctx.intercept().teammate_cycles() &&
                       me.cycles < ctx.TheirCycles() + 2;
    const bool shot = me.reachable() && ShotOnGoal(ctx) &&
                      me.cycles <= ctx.TheirCycles() + options_.shot_chase_lead;
    if ((first || shot) && InOurPenaltyArea(me.ball_pos, sp, -options_.chase_area_margin)) {
      InterceptSkillOptions io;
      io.max_power = stamina.LimitDashPower(self, ctx.type(), sp, 100.0, RunUrgency::kCritical);
      return InterceptCmd(ctx, io);
    }
  }

  const Vector2D guarded =
      options_.guard_their_ball_point && mode.IsPlayOn() && ctx.TheirCycles() < ctx.OurCycles()
          ? ctx.TheirBallPoint()
          : w.ball.pos;
  const Vector2D spot = GuardSpot(guarded, sp);
  GoToPointOptions go;
  go.dist_thr = options_.arrive_dist;
  go.omni_dash_dist = 3.0;
  go.back_dash_dist = 5.0;
  go.max_power = stamina.LimitDashPower(
      self, ctx.type(), sp, 100.0, w.ball.pos.x < 0.0 ? RunUrgency::kCritical : RunUrgency::kNormal,
      ctx.HalfCyclesLeft());
  if (auto cmd = GoToPoint(ctx.body(), self, spot, go)) return *cmd;
  return SquareToBall(ctx);
}

BodyCmd Goalie::SquareToBall(const DecisionContext& ctx) const {
  const SelfState& self = ctx.self();
  const double to_ball = (ctx.ball().pos - self.pos).Angle();
  // The perpendicular nearer the current body.
  const double a = NormalizeAngle(to_ball + 90.0);
  const double b = NormalizeAngle(to_ball - 90.0);
  const double target =
      std::fabs(AngleDiff(a, self.body)) <= std::fabs(AngleDiff(b, self.body)) ? a : b;
  if (std::fabs(AngleDiff(target, self.body)) <= options_.square_tolerance) return TurnCmd{0.0};
  return TurnToAngle(ctx.body(), self, target);
}

}  // namespace ss2d
