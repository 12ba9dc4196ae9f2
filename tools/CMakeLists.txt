# tools/: offline measurement tools over match logs.
#   rcg_reader       ss2d_rcg: .rcg (v6 text) shows, play modes, teams, params
#   world_accuracy   ss2d-world-accuracy TRACE_DIR RCG: world-model error vs truth
#   intercept_eval   ss2d-intercept-eval RCG: first-to-ball prediction vs truth
#   admin            ss2d-admin: BrainAdmin command line, strategy-file checks
ss2d_library(ss2d_rcg
  SRCS rcg_reader.cc
  DEPS absl::status absl::statusor absl::strings)
ss2d_library(ss2d_world_accuracy
  SRCS world_accuracy.cc
  DEPS ss2d_rcg absl::strings absl::str_format)
ss2d_library(ss2d_intercept_eval
  SRCS intercept_eval.cc
  DEPS ss2d_rcg ss2d_physics ss2d_params absl::str_format)
ss2d_executable(ss2d-world-accuracy
  SRCS world_accuracy_main.cc
  DEPS ss2d_world_accuracy)
ss2d_executable(ss2d-intercept-eval
  SRCS intercept_eval_main.cc
  DEPS ss2d_intercept_eval)

# ss2d-admin: the BrainAdmin command line (tools/admin).
add_subdirectory(admin)

# ss2d-report: latency report over decision traces and proxy stats (Python).
add_subdirectory(report)

# ss2d-replay: re-runs session recordings offline (tools/replay).
add_subdirectory(replay)
