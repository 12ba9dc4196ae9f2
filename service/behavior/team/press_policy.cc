#include "service/behavior/team/press_policy.h"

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

}  // namespace ss2d
