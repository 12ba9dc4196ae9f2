// PlayerType: one heterogeneous player type as the server announced it.
//
// The raw fields come from the server's player_type message (id 0 is the
// default type); the derived values (kickable area, real maximum speed, ...)
// are computed once by PlayerType::Derive from the ServerParam and the raw
// fields. A value type; immutable once derived.
#ifndef SS2D_SERVICE_PARAMS_PLAYER_TYPE_H_
#define SS2D_SERVICE_PARAMS_PLAYER_TYPE_H_

#include "service/params/server_param.h"

namespace ss2d {

struct PlayerType {
  int id = 0;
  double player_speed_max = 1.05;
  double stamina_inc_max = 45.0;
  double player_decay = 0.4;
  double inertia_moment = 5.0;
  double dash_power_rate = 0.006;
  double player_size = 0.3;
  double kickable_margin = 0.7;
  double kick_rand = 0.1;
  double extra_stamina = 50.0;
  double effort_max = 1.0;
  double effort_min = 0.6;
  double kick_power_rate = 0.027;
  double foul_detect_probability = 0.5;
  double catchable_area_l_stretch = 1.0;

  // Derived (see Derive).
  // player_size + ball_size + kickable_margin.
  double kickable_area = 0.0;
  // The speed the type reaches when dashing at full power with effort_max,
  // capped by player_speed_max.
  double real_speed_max = 0.0;
  // Cycles of full-power dashes from rest to reach 99% of real_speed_max.
  int cycles_to_reach_max_speed = 0;
  // Longest catchable distance (catchable_area_l * stretch, with delta).
  double max_catchable_dist = 0.0;

  // Returns this type with the derived values filled in.
  PlayerType Derive(const ServerParam& sp) const;
};

}  // namespace ss2d

#endif  // SS2D_SERVICE_PARAMS_PLAYER_TYPE_H_
