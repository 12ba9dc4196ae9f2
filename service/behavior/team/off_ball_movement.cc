#include "service/behavior/team/off_ball_movement.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace ss2d {
namespace {

// Distance from `p` to the segment a-b.
double SegmentDist(const Vector2D& p, const Vector2D& a, const Vector2D& b) {
  const Vector2D ab = b - a;
  const double len2 = ab.SquaredLength();
  if (len2 <= 0.0) return p.Dist(a);
  const double t = std::clamp((p - a).Dot(ab) / len2, 0.0, 1.0);
  return p.Dist(a + ab * t);
}

}  // namespace

Vector2D SupportPositioner::SupportTarget(const DecisionContext& ctx, const Vector2D& home,
                                          const Vector2D& ball_at) const {
  const WorldState& w = ctx.world();
  const ServerParam& sp = ctx.sp();
  const SupportOptions& o = options_;
  const double half_l = sp.pitch_length * 0.5 - o.pitch_inset;
  const double half_w = sp.pitch_width * 0.5 - o.pitch_inset;
  Vector2D best = home;
  double best_score = -std::numeric_limits<double>::max();
  const int steps = static_cast<int>(std::floor(o.search_radius / o.grid_step));
  for (int i = -steps; i <= steps; ++i) {
    for (int j = -steps; j <= steps; ++j) {
      const Vector2D p = home + Vector2D(i * o.grid_step, j * o.grid_step);
      if (p.Dist(home) > o.search_radius + 1e-9) continue;
      if (std::fabs(p.x) > half_l || std::fabs(p.y) > half_w) continue;
      if (p.x > w.offside_line_x - o.offside_margin) continue;
      const double bd = p.Dist(ball_at);
      if (bd < o.min_ball_dist || bd > o.max_ball_dist) continue;
      double lane = o.lane_cap;
      for (const PlayerState& opp : w.opponents) {
        lane = std::min(lane, SegmentDist(opp.pos, ball_at, p));
        lane = std::min(lane, opp.pos.Dist(p) * 0.7);
      }
      const double score =
          o.lane_weight * lane + o.progress_weight * (p.x - home.x) - o.home_weight * p.Dist(home);
      if (score > best_score) {
        best_score = score;
        best = p;
      }
    }
  }
  return best;
}

}  // namespace ss2d
