# service/physics: exact, noise-free rcssserver physics and intercept
# estimation (ball, body, kick, kick planning, tackle/catch, collisions).
ss2d_library(ss2d_physics
  SRCS
    ball_model.cc
    player_model.cc
    kick_model.cc
    kick_planner.cc
    tackle_and_catch.cc
    collision.cc
    intercept_table.cc
  DEPS ss2d_params ss2d_geom)
