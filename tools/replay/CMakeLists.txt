# tools/replay: ss2d-replay, offline re-runs of session recordings
# (ss2d-brain --record_dir) through the brain's world model and strategy.
ss2d_library(ss2d_replay
  SRCS replayer.cc rcg_fullstate.cc
  DEPS ss2d_serving ss2d_rcg absl::str_format)
ss2d_executable(ss2d-replay
  SRCS replay_main.cc
  DEPS ss2d_replay ss2d_tracker_flags absl::flags absl::flags_parse)
