#include "service/behavior/team/defensive_assigner.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace ss2d {
namespace {

// Unit vector of v, or zero.
Vector2D Unit(const Vector2D& v) {
  const double l = v.Length();
  return l > 1e-9 ? v * (1.0 / l) : Vector2D();
}

}  // namespace

std::vector<Vector2D> ProximityAssigner::Zones(const Vector2D& ball) const {
  std::vector<Vector2D> zones;
  if (!options_.cover_zones) return zones;
  if (ball.x >= options_.zone_ball_x || std::fabs(ball.y) <= options_.zone_ball_abs_y) return zones;
  const double side = ball.y > 0.0 ? 1.0 : -1.0;
  zones.emplace_back(options_.cutback_x,
                     std::clamp(ball.y * options_.cutback_y_share, -options_.cutback_max_abs_y,
                                options_.cutback_max_abs_y));
  zones.emplace_back(options_.far_post_x, -side * options_.far_post_abs_y);
  return zones;
}

MarkAssignment ProximityAssigner::Assign(const WorldState& w, const TeamHomes& homes,
                                         int chaser_unum, const ServerParam& sp) const {
  MarkAssignment out;
  out.opponent.fill(-1);
  const Vector2D goal(-sp.pitch_length * 0.5, 0.0);
  std::vector<int> order;
  for (size_t i = 0; i < w.opponents.size(); ++i) {
    const PlayerState& o = w.opponents[i];
    if (o.goalie) continue;
    if (o.pos.x - goal.x > options_.max_mark_x_from_goal) continue;
    // The opponent on the ball is the chaser's job.
    if (o.pos.Dist(w.ball.pos) < 2.0) continue;
    order.push_back(static_cast<int>(i));
  }
  std::sort(order.begin(), order.end(), [&](int a, int b) {
    return w.opponents[static_cast<size_t>(a)].pos.Dist(goal) <
           w.opponents[static_cast<size_t>(b)].pos.Dist(goal);
  });
  std::array<bool, 12> used{};
  used[0] = true;
  used[1] = true;  // the goalie
  if (chaser_unum >= 1 && chaser_unum <= 11) used[static_cast<size_t>(chaser_unum)] = true;
  for (int u : options_.free_unums) {
    if (u >= 1 && u <= 11) used[static_cast<size_t>(u)] = true;
  }
  // The nearest free field player (by home) to `p` within `max_dist`, or 0.
  auto nearest_free = [&](const Vector2D& p, double max_dist) {
    int best = 0;
    double best_d = max_dist;
    for (int u = 2; u <= 11; ++u) {
      if (used[static_cast<size_t>(u)]) continue;
      const double d = homes[static_cast<size_t>(u)].Dist(p);
      if (d < best_d) {
        best_d = d;
        best = u;
      }
    }
    return best;
  };
  for (const Vector2D& z : Zones(w.ball.pos)) {
    bool taken = false;
    for (int idx : order) {
      taken = taken || w.opponents[static_cast<size_t>(idx)].pos.Dist(z) < options_.zone_taken_dist;
    }
    if (taken) continue;
    const int u = nearest_free(z, options_.max_zone_dist);
    if (u == 0) continue;
    used[static_cast<size_t>(u)] = true;
    out.zone[static_cast<size_t>(u)] = true;
    out.spot[static_cast<size_t>(u)] = z;
  }
  for (int idx : order) {
    const Vector2D opp = w.opponents[static_cast<size_t>(idx)].pos;
    const int best = nearest_free(opp, options_.max_assign_dist);
    if (best == 0) continue;
    used[static_cast<size_t>(best)] = true;
    out.opponent[static_cast<size_t>(best)] = idx;
    Vector2D dir = Unit(goal - opp) + Unit(w.ball.pos - opp) * options_.ball_side_weight;
    if (dir.Length() < 1e-6) dir = goal - opp;
    out.spot[static_cast<size_t>(best)] = opp + dir.WithLength(options_.mark_dist);
  }
  return out;
}

}  // namespace ss2d
