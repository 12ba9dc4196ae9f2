// FatigueTracker: the stamina each of our players has spent this half, as
// the online coach can tell it from see_global (which has no stamina):
// the dash that explains a player's velocity change between two
// consecutive cycles (rcssserver: vel += accel, pos += vel, vel *= decay,
// accel = power * dash_power_rate * effort), summed over the half.
//
// What a player spends comes back from the half's stamina_capacity
// (recovery draws on it whenever stamina is below the maximum), so a
// player whose spend this half nears stamina_capacity + stamina_max is
// about to stand still: the coach's late substitutions pick him. The
// estimate leaves out kicks and turns (they cost no stamina), clips each
// cycle's inferred power to [0, max_dash_power], drops the cycles below
// `noise_power` (player_rand's noise on a gliding player) and those after
// a gap or a move by the rules; side and back dashes read low, collisions
// high. A new half starts every half_time_cycles. Not thread-safe.
#ifndef SS2D_CLIENT_AGENT_COACH_FATIGUE_TRACKER_H_
#define SS2D_CLIENT_AGENT_COACH_FATIGUE_TRACKER_H_

#include <array>
#include <vector>

#include "service/geom/vector2d.h"
#include "service/params/player_type.h"
#include "service/params/server_param.h"

namespace ss2d::agent {

class FatigueTracker {
 public:
  FatigueTracker(std::vector<PlayerType> types, const ServerParam& sp, double noise_power = 10.0);

  // Our player `unum` (1..11) is a new player of type `type_id` (the
  // kick-off's, or a substitute): he has spent nothing yet.
  void StartPlayer(int unum, int type_id);
  // Our player's velocity as see_global gives it at `time`; `moved_by_rules`
  // when the play mode may have placed him (not play_on).
  void Observe(int time, int unum, const Vector2D& vel, bool moved_by_rules);
  // Dash power spent this half (0 for an unknown unum).
  double Spent(int unum) const;

 private:
  struct Track {
    int type_id = 0;
    int last_time = -1;
    Vector2D last_vel;
    int half = 0;
    double spent = 0.0;
  };

  std::vector<PlayerType> types_;
  ServerParam sp_;
  double noise_power_;
  std::array<Track, 12> tracks_{};
};

}  // namespace ss2d::agent

#endif  // SS2D_CLIENT_AGENT_COACH_FATIGUE_TRACKER_H_
