# tests/physics: formula tests on hand-computed cases, property tests, and
# replay tests against a real rcssserver 19 recording (tests/data).
ss2d_test(physics_test
  SRCS
    ball_model_test.cc
    player_model_test.cc
    kick_model_test.cc
    kick_planner_test.cc
    tackle_and_catch_test.cc
    collision_test.cc
    intercept_table_test.cc
    replay_test.cc
  DEPS ss2d_physics
  LABELS physics)

# Replay of 120 cycles of one of our own full matches (.rcg shows + the
# .rcl's body commands, tests/data/rcg) against the models, all 22 players.
ss2d_test(physics_match_replay_test
  SRCS match_replay_test.cc
  DEPS ss2d_physics ss2d_rcg ss2d_intercept_eval
  LABELS physics)
