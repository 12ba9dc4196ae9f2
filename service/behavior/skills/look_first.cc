#include "service/behavior/skills/look_first.h"

#include <cmath>

#include "service/geom/angle.h"

namespace ss2d {

std::optional<LookFirstStep> LookFirst::Step(const DecisionContext& ctx, double view_half) {
  const WorldState& w = ctx.world();
  if (w.cycle - last_cycle_ > options_.reset_cycles) {
    looks_ = 0;
    decided_ = false;
  }
  last_cycle_ = w.cycle;
  if (options_.max_looks <= 0 || decided_ || looks_ >= options_.max_looks ||
      !w.play_mode.IsPlayOn() || w.ball.pos.x > options_.max_ball_x ||
      ctx.TheirCycles() < options_.min_opponent_cycles) {
    decided_ = true;
    return std::nullopt;
  }
  LookFirstStep step;
  const PlayerState* stalest = nullptr;
  for (const PlayerState& o : w.opponents) {
    if (o.pos_count < options_.min_pos_count || o.pos.Dist(w.ball.pos) > options_.radius) continue;
    step.look.push_back({o.pos + o.vel, options_.weight, o.pos_count});
    if (stalest == nullptr || o.pos_count > stalest->pos_count) stalest = &o;
  }
  if (stalest == nullptr) {
    decided_ = true;
    return std::nullopt;
  }
  const SelfState& self = w.self;
  const Vector2D eye = self.pos + self.vel;
  const Vector2D goal(ctx.sp().pitch_length * 0.5, 0.0);
  // Face the goal (the next kick's usual side) unless the neck cannot reach
  // the stalest opponent from the body's present direction.
  const double reach = ctx.sp().max_neck_angle + view_half - options_.neck_margin;
  const double off = std::fabs(AngleDiff((stalest->pos - eye).Angle(), self.body));
  step.face = off > reach ? stalest->pos : goal;
  ++looks_;
  return step;
}

}  // namespace ss2d
