#include "service/behavior/skills/tackle_decision.h"

#include <algorithm>
#include <cmath>

#include "service/physics/tackle_and_catch.h"

namespace ss2d {
namespace {

// Their fastest cycles minus our teammates' to the ball leaving with
// `vel`, from the cycle after the tackle (the tackled player has the ball
// now; self is frozen for tackle_cycles and left out).
int ReachMargin(const DecisionContext& ctx, const Vector2D& vel) {
  const WorldState& w = ctx.world();
  const InterceptEstimator& est = ctx.models().intercept();
  const BallKinematics ball{w.ball.pos + vel, vel * ctx.sp().ball_decay};
  constexpr int kNever = InterceptResult::kNever;
  int ours = kNever;
  int theirs = kNever;
  for (const PlayerState& t : w.teammates) {
    const InterceptResult r = est.Estimate(ctx.AsInterceptPlayer(t), ball);
    if (r.reachable()) ours = std::min(ours, r.cycles);
  }
  for (const PlayerState& o : w.opponents) {
    const InterceptResult r = est.Estimate(ctx.AsInterceptPlayer(o), ball);
    if (r.reachable()) theirs = std::min(theirs, r.cycles);
  }
  if (ours == kNever && theirs == kNever) return 0;
  if (ours == kNever) return -100;
  if (theirs == kNever) return 100;
  return theirs - ours;
}

}  // namespace

std::optional<TackleCmd> DecideTackle(const DecisionContext& ctx, const TackleOptions& options) {
  const WorldState& w = ctx.world();
  if (!w.play_mode.IsPlayOn() || ctx.kickable() || w.self.tackle_expires > 0) return std::nullopt;
  const ServerParam& sp = ctx.sp();
  const double p = TackleSuccessProbability(sp, w.self.pos, w.self.body, w.ball.pos);
  const bool danger =
      w.ball.pos.x < options.danger_x && std::fabs(w.ball.pos.y) < options.danger_max_abs_y;
  const double need = danger ? options.min_probability_danger : options.min_probability;
  if (p < need) return std::nullopt;

  // Only when they have the ball or get it first.
  const int theirs = ctx.TheirCycles();
  const int ours = ctx.OurCycles();
  const bool they_control = theirs == 0;
  const bool they_first = theirs + options.opponent_lead <= ours;
  if (!they_control && !they_first) return std::nullopt;

  const Vector2D goal(sp.pitch_length * 0.5, 0.0);
  double best_dir = 0.0;
  double best_score = -1e9;
  for (double dir = -180.0; dir < 180.0; dir += options.dir_step) {
    const Vector2D accel = TackleAccel(sp, w.self.pos, w.self.body, w.ball.pos, dir);
    const Vector2D vel = ctx.models().ball().ApplyAccel(w.ball.vel, accel);
    // Toward their goal; clearing sideways out of our box is fine too.
    const Vector2D to_goal = (goal - w.ball.pos).WithLength(1.0);
    double score = vel.Dot(to_goal);
    if (w.ball.pos.x < options.danger_x) score = vel.x + 0.3 * std::fabs(vel.y);
    if (options.reach_weight > 0.0) {
      const int margin = ReachMargin(ctx, vel);
      score += options.reach_weight *
               std::clamp(margin, -options.reach_cap_cycles, options.reach_cap_cycles);
    }
    if (score > best_score) {
      best_score = score;
      best_dir = dir;
    }
  }
  return TackleCmd{best_dir, false};
}

}  // namespace ss2d
