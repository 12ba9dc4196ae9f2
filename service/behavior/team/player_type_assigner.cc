#include "service/behavior/team/player_type_assigner.h"

#include <algorithm>
#include <cmath>

namespace ss2d {
namespace {

// True when a is a better field player's type than b.
bool FasterThan(const PlayerType& a, const PlayerType& b, double tie) {
  if (std::fabs(a.real_speed_max - b.real_speed_max) > tie)
    return a.real_speed_max > b.real_speed_max;
  if (a.cycles_to_reach_max_speed != b.cycles_to_reach_max_speed)
    return a.cycles_to_reach_max_speed < b.cycles_to_reach_max_speed;
  if (a.stamina_inc_max != b.stamina_inc_max) return a.stamina_inc_max > b.stamina_inc_max;
  return a.id < b.id;
}

// True when a is a better goalie's type than b.
bool ReachesFartherThan(const PlayerType& a, const PlayerType& b) {
  if (std::fabs(a.max_catchable_dist - b.max_catchable_dist) > 1e-6)
    return a.max_catchable_dist > b.max_catchable_dist;
  return FasterThan(a, b, 0.0);
}

}  // namespace

std::array<int, 12> AssignPlayerTypes(const std::vector<PlayerType>& types,
                                      const PlayerTypeAssignerOptions& options) {
  std::array<int, 12> result;
  result.fill(-1);
  std::vector<int> left(types.size(), std::max(0, options.pt_max));

  // The serving order: priority (valid field unums, once), the other field
  // players by unum, the goalie last.
  std::vector<int> order;
  auto add = [&](int unum) {
    if (unum < 1 || unum > 11) return;
    if (std::find(order.begin(), order.end(), unum) != order.end()) return;
    order.push_back(unum);
  };
  for (int unum : options.priority)
    if (unum != options.goalie_unum) add(unum);
  for (int unum = 1; unum <= 11; ++unum)
    if (unum != options.goalie_unum) add(unum);
  add(options.goalie_unum);

  for (int unum : order) {
    const bool goalie = unum == options.goalie_unum;
    int best = -1;
    for (size_t i = 0; i < types.size(); ++i) {
      if (left[i] <= 0) continue;
      if (best < 0) {
        best = static_cast<int>(i);
        continue;
      }
      const PlayerType& t = types[i];
      const PlayerType& b = types[static_cast<size_t>(best)];
      if (goalie ? ReachesFartherThan(t, b) : FasterThan(t, b, options.speed_tie))
        best = static_cast<int>(i);
    }
    if (best < 0) continue;
    --left[static_cast<size_t>(best)];
    result[static_cast<size_t>(unum)] = types[static_cast<size_t>(best)].id;
  }
  return result;
}

}  // namespace ss2d
