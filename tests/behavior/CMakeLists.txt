# tests/behavior: formation, basic skills and the baseline strategy on
# constructed world states.
ss2d_test(behavior_test
  SRCS baseline_strategy_test.cc
  DEPS ss2d_behavior
  LABELS behavior)
