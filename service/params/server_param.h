// ServerParam: the rcssserver parameters the brain's models use.
//
// A plain value type with the server's defaults (rcssserver 19.0.0); the
// session fills it from the server_param message it receives at init (see
// service/serving/proto_convert.h), so a server run with other settings is
// modelled with those. Immutable once built; safe to share between threads.
#ifndef SS2D_SERVICE_PARAMS_SERVER_PARAM_H_
#define SS2D_SERVICE_PARAMS_SERVER_PARAM_H_

namespace ss2d {

struct ServerParam {
  // Pitch geometry (fixed in the server, not sent).
  double pitch_length = 105.0;
  double pitch_width = 68.0;
  double pitch_margin = 5.0;
  double goal_width = 14.02;
  double goal_depth = 2.44;
  double penalty_area_length = 16.5;
  double penalty_area_width = 40.32;
  double goal_area_length = 5.5;
  double goal_area_width = 18.32;
  double center_circle_r = 9.15;
  double goal_post_radius = 0.06;

  // Ball.
  double ball_size = 0.085;
  double ball_decay = 0.94;
  double ball_rand = 0.05;
  double ball_speed_max = 3.0;
  double ball_accel_max = 2.7;
  double stopped_ball_vel = 0.01;

  // Player defaults (the per-type values live in PlayerType).
  double player_size = 0.3;
  double player_decay = 0.4;
  double player_rand = 0.1;
  double player_accel_max = 1.0;
  double player_speed_max = 1.05;
  double inertia_moment = 5.0;
  double kickable_margin = 0.7;
  double kick_rand = 0.1;

  // Commands.
  double max_power = 100.0;
  double min_power = -100.0;
  double max_dash_power = 100.0;
  double min_dash_power = 0.0;
  double max_dash_angle = 180.0;
  double min_dash_angle = -180.0;
  double dash_angle_step = 1.0;
  double side_dash_rate = 0.4;
  double back_dash_rate = 0.7;
  double max_moment = 180.0;
  double min_moment = -180.0;
  double max_neck_moment = 180.0;
  double min_neck_moment = -180.0;
  double max_neck_angle = 90.0;
  double min_neck_angle = -90.0;
  double kick_power_rate = 0.027;
  double dash_power_rate = 0.006;

  // Stamina model.
  double stamina_max = 8000.0;
  double stamina_inc_max = 45.0;
  double stamina_capacity = 130600.0;
  double extra_stamina = 50.0;
  double recover_dec_thr = 0.3;
  double recover_dec = 0.002;
  double recover_min = 0.5;
  double recover_init = 1.0;
  double effort_dec_thr = 0.3;
  double effort_dec = 0.005;
  double effort_inc_thr = 0.6;
  double effort_inc = 0.01;
  double effort_min = 0.6;
  double effort_init = 1.0;

  // Tackle.
  double tackle_dist = 2.0;
  double tackle_back_dist = 0.0;
  double tackle_width = 1.25;
  double tackle_exponent = 6.0;
  double foul_exponent = 10.0;
  double tackle_power_rate = 0.027;
  double max_tackle_power = 100.0;
  double max_back_tackle_power = 0.0;
  double tackle_rand_factor = 2.0;
  int tackle_cycles = 10;

  // Catch (goalie).
  double catchable_area_l = 1.2;
  double catchable_area_w = 1.0;
  double catch_probability = 1.0;
  double max_catch_angle = 90.0;
  double min_catch_angle = -90.0;
  int catch_ban_cycle = 5;
  int goalie_max_moves = 2;

  // Perception.
  double visible_angle = 90.0;
  double visible_distance = 3.0;
  double quantize_step = 0.1;
  double quantize_step_l = 0.01;
  double audio_cut_dist = 50.0;
  int say_msg_size = 10;

  // Rules and timing.
  double offside_active_area_size = 2.5;
  double offside_kick_margin = 9.15;
  bool use_offside = true;
  int half_time_cycles = 3000;
  int nr_normal_halfs = 2;
  int simulator_step_ms = 100;
  int synch_offset_ms = 60;
  bool synch_mode = false;
  bool fullstate_l = false;
  bool fullstate_r = false;
  int drop_ball_time = 100;
};

}  // namespace ss2d

#endif  // SS2D_SERVICE_PARAMS_SERVER_PARAM_H_
