#include "service/behavior/team/defensive_assigner.h"

#include <algorithm>
#include <vector>

namespace ss2d {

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
  for (int idx : order) {
    const Vector2D opp = w.opponents[static_cast<size_t>(idx)].pos;
    int best = 0;
    double best_d = options_.max_assign_dist;
    for (int u = 2; u <= 11; ++u) {
      if (used[static_cast<size_t>(u)]) continue;
      const double d = homes[static_cast<size_t>(u)].Dist(opp);
      if (d < best_d) {
        best_d = d;
        best = u;
      }
    }
    if (best == 0) continue;
    used[static_cast<size_t>(best)] = true;
    out.opponent[static_cast<size_t>(best)] = idx;
    out.spot[static_cast<size_t>(best)] = opp + (goal - opp).WithLength(options_.mark_dist);
  }
  return out;
}

}  // namespace ss2d
