# service/strategy: named strategy definitions (compiled in or loaded from
# strategy files in protobuf text format), the store of who plays which
# (hot swap), and the directory loader/watcher.
ss2d_library(ss2d_strategy
  SRCS
    strategy_definition.cc
    strategy_store.cc
    strategy_spec.cc
    strategy_files.cc
  DEPS ss2d_behavior ss2d_chain ss2d_proto absl::status absl::statusor absl::strings
    absl::synchronization absl::time Threads::Threads)
