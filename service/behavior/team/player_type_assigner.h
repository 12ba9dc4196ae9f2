// PlayerTypeAssigner: which heterogeneous player type each of our players
// gets before the kick-off (the online coach sends the result as
// change_player_type commands).
//
// rcssserver 19 offers `player_types` (18) random types; a team may field
// each at most `pt_max` (1) times, and every player it does not substitute
// before the kick-off gets the lowest unused type in uniform-number order
// (so without a coach unum n plays type n-1, whatever its role). Field
// players are served in `priority` order, each taking the fastest type left:
// the highest real_speed_max, types within `speed_tie` of it ranked by fewer
// cycles to reach it, then by more stamina_inc_max. The goalie, served last,
// takes the type left with the longest catch reach (max_catchable_dist),
// ties by speed. Unums missing from `priority` are served after it in unum
// order. Pure function of its inputs; thread-safe.
#ifndef SS2D_SERVICE_BEHAVIOR_TEAM_PLAYER_TYPE_ASSIGNER_H_
#define SS2D_SERVICE_BEHAVIOR_TEAM_PLAYER_TYPE_ASSIGNER_H_

#include <array>
#include <vector>

#include "service/params/player_type.h"

namespace ss2d {

struct PlayerTypeAssignerOptions {
  // Field players in the order they choose (DynamicFormation's 4-3-3: the
  // centre backs, who face their fastest forwards, then the centre forward
  // and the wingers, the holding midfielder, the full backs, the
  // midfielders).
  std::vector<int> priority = {2, 3, 10, 9, 11, 6, 4, 5, 7, 8};
  int goalie_unum = 1;
  // Types this close in real_speed_max (m/cycle) count as equally fast.
  double speed_tie = 0.01;
  // How many times one type may be fielded (player::pt_max).
  int pt_max = 1;
};

// types[i] must describe type id i, with derived values (PlayerType::Derive).
// Returns the type for unum 1..11 at index unum (index 0 unused); -1 where
// no type is left.
std::array<int, 12> AssignPlayerTypes(const std::vector<PlayerType>& types,
                                      const PlayerTypeAssignerOptions& options = {});

}  // namespace ss2d

#endif  // SS2D_SERVICE_BEHAVIOR_TEAM_PLAYER_TYPE_ASSIGNER_H_
