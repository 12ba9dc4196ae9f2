# tests/world_perception: the perception world model on synthetic v18 sees
# and on a recorded transcript with fullstate ground truth.
ss2d_test(world_perception_test
  SRCS
    landmarks_test.cc
    self_localizer_test.cc
    trackers_test.cc
    role_model_test.cc
    motion_model_test.cc
    say_codec_test.cc
    replay_test.cc
    ball_filter_test.cc
    fast_random_test.cc
    log_quantizer_test.cc
  DEPS ss2d_perception ss2d_protocol
  LABELS unit)
