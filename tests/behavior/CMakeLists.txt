# tests/behavior: formation, skills, team parts and the strategies on
# constructed world states.
ss2d_test(behavior_test
  SRCS
    baseline_strategy_test.cc
    skills_test.cc
    team_test.cc
    goalie_shot_test.cc
    strategy_test.cc
    player_type_assigner_test.cc
  DEPS ss2d_behavior
  LABELS behavior)
