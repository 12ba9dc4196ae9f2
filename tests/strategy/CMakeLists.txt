# tests/strategy: strategy files (parse, validate, the shipped files equal
# the compiled-in strategies), the directory loader and its watcher.
ss2d_test(strategy_test
  SRCS
    strategy_spec_test.cc
    strategy_files_test.cc
  DEPS ss2d_strategy
  LABELS strategy)
target_compile_definitions(strategy_test PRIVATE
    SS2D_STRATEGY_DIR="${PROJECT_SOURCE_DIR}/strategies")
