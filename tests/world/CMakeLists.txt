# tests/world: play modes, parameter conversion, the fullstate world model.
ss2d_test(world_test
  SRCS
    play_mode_test.cc
    param_convert_test.cc
    fullstate_world_model_test.cc
    opponent_types_test.cc
  DEPS ss2d_world
  LABELS world)

# Replays a real transcript through the proxy's parser when it is built.
if(TARGET ss2d_protocol)
  ss2d_test(world_transcript_test
    SRCS fullstate_transcript_test.cc
    DEPS ss2d_world ss2d_protocol
    LABELS world)
endif()
