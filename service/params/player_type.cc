#include "service/params/player_type.h"

#include <algorithm>
#include <cmath>

namespace ss2d {

PlayerType PlayerType::Derive(const ServerParam& sp) const {
  PlayerType t = *this;
  t.kickable_area = player_size + sp.ball_size + kickable_margin;

  // Terminal speed of v = (v + a) * decay with a = max_power * dpr * effort:
  // v_inf = a * decay / (1 - decay) measured after decay, but the server
  // caps the speed before decay (v + a <= speed_max), so the highest speed
  // a player shows right after an accelerated step is min(a / (1 - decay),
  // speed_max).
  const double accel = std::min(sp.max_dash_power * dash_power_rate * effort_max,
                                sp.player_accel_max);
  t.real_speed_max = std::min(accel / (1.0 - player_decay), player_speed_max);

  double speed = 0.0;
  int cycles = 0;
  while (cycles < 100) {
    speed = std::min(speed + accel, player_speed_max);
    ++cycles;
    if (speed >= t.real_speed_max * 0.99) break;
    speed *= player_decay;
  }
  t.cycles_to_reach_max_speed = cycles;

  const double delta = sp.catchable_area_l * (catchable_area_l_stretch - 1.0);
  const double l_max = sp.catchable_area_l + delta;
  t.max_catchable_dist = std::hypot(l_max, sp.catchable_area_w * 0.5);
  return t;
}

}  // namespace ss2d
