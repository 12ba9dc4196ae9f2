#include "service/behavior/team/press_policy.h"

#include <algorithm>
#include <cmath>
#include <cstddef>

namespace ss2d {

PressRole PressPolicy::Role(const DecisionContext& ctx) const {
  const WorldState& w = ctx.world();
  if (w.self.goalie || !w.play_mode.IsPlayOn()) return PressRole::kNone;
  const int mine = ctx.intercept().self_cycles();
  // Rank among our field players (ties: the lower unum first).
  int faster = 0;
  const auto& tm = ctx.intercept().teammates();
  for (size_t i = 0; i < w.teammates.size() && i < tm.size(); ++i) {
    const PlayerState& t = w.teammates[i];
    if (t.goalie || t.unum <= 0) continue;
    const int c = ctx.TeammateCycles(i, options_.teammate_staleness_factor);
    if (c < mine || (c == mine && t.unum < w.self.unum)) ++faster;
  }
  if (faster == 0) return PressRole::kChase;
  if (faster > 1) return PressRole::kNone;
  if (ctx.TheirCycles() >= ctx.OurCycles()) return PressRole::kNone;
  const Vector2D p = ctx.TheirBallPoint();
  const bool shot_zone =
      p.x >= options_.shot_zone_min_x && std::fabs(p.y) < options_.shot_zone_abs_y;
  if (p.x > options_.block_x || (p.x < options_.min_block_x && !shot_zone)) {
    return PressRole::kNone;
  }
  if (w.self.pos.Dist(BlockSpot(ctx)) > options_.max_block_run) return PressRole::kNone;
  return PressRole::kBlock;
}

Vector2D PressPolicy::BlockSpot(const DecisionContext& ctx) const {
  const Vector2D p = ctx.TheirBallPoint();
  Vector2D goal(-ctx.sp().pitch_length * 0.5, 0.0);
  if (std::fabs(p.y) >= options_.block_wide_min_abs_y) goal.y = p.y * options_.block_wide_y_share;
  const Vector2D to_goal = goal - p;
  if (to_goal.Length() <= options_.block_dist) return goal + Vector2D(1.0, 0.0);
  return p + to_goal.WithLength(options_.block_dist);
}

std::optional<Vector2D> PressPolicy::DribblerPathSpot(const DecisionContext& ctx) const {
  if (options_.dribbler_speed <= 0.0) return std::nullopt;
  const WorldState& w = ctx.world();
  if (!w.play_mode.IsPlayOn() || ctx.TheirCycles() != 0) return std::nullopt;
  const int f = ctx.intercept().fastest_opponent();
  if (f < 0 || static_cast<size_t>(f) >= w.opponents.size()) return std::nullopt;
  const PlayerState& holder = w.opponents[static_cast<size_t>(f)];
  if (holder.pos.x > options_.dribbler_max_x) return std::nullopt;
  if (w.self.pos.Dist(holder.pos) <= options_.dribbler_close_dist) return std::nullopt;

  const ServerParam& sp = ctx.sp();
  const double half_length = sp.pitch_length * 0.5;
  const double half_width = sp.pitch_width * 0.5;
  constexpr double kMovingSpeed = 0.2;
  Vector2D dir = Vector2D(-half_length, 0.0) - holder.pos;
  if (w.ball.vel.Length() > kMovingSpeed) {
    dir = w.ball.vel;
  } else if (holder.vel_count <= 2 && holder.vel.Length() > kMovingSpeed) {
    dir = holder.vel;
  }
  if (dir.Length() < 1e-6) return std::nullopt;
  const Vector2D step = dir.WithLength(options_.dribbler_speed);

  const InterceptPlayer me = SelfInterceptPlayer(w);
  const InterceptEstimator& est = ctx.models().intercept();
  for (int t = 1; t <= options_.dribbler_max_cycles; ++t) {
    Vector2D q = holder.pos + step * static_cast<double>(t);
    q.x = std::clamp(q.x, -half_length, half_length);
    q.y = std::clamp(q.y, -half_width, half_width);
    const InterceptResult r = est.Estimate(me, BallKinematics{q, Vector2D()});
    if (r.reachable() && r.cycles <= t) return q;
  }
  return std::nullopt;
}

}  // namespace ss2d
