# tests/tools: the .rcg reader on a real excerpt, the accuracy math
# (percentiles, buckets, identity matching, cycle alignment) on constructed
# data, and regression tests for the two perception bugs the tools found
# (self dead reckoning off the pitch, referee ball moves taken as velocity),
# and the intercept eval on a constructed tackled pass.
ss2d_test(tools_test
  SRCS
    rcg_reader_test.cc
    world_accuracy_test.cc
    self_model_bound_test.cc
    ball_jump_test.cc
    intercept_eval_test.cc
  DEPS ss2d_rcg ss2d_world_accuracy ss2d_intercept_eval ss2d_perception
  LABELS unit)
