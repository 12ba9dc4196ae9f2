# tests/e2e: the proxy end to end: a fake rcssserver (in the test) replaying
# recorded transcripts, a real ss2d-brain and a real ss2d-agent process.
ss2d_test(e2e_test
  SRCS
    e2e_test.cc
    fake_rcssserver.cc
    child_process.cc
    command_checker.cc
    fake_brain.cc
  DEPS ss2d_proto absl::status absl::statusor Threads::Threads
  LABELS e2e)
target_compile_definitions(e2e_test PRIVATE SS2D_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# The test runs the binaries; build them first.
add_dependencies(e2e_test ss2d-agent ss2d-brain)

# The runtime's pure parts (fallback, stats) and the command checker.
ss2d_test(agent_runtime_test
  SRCS
    agent_runtime_test.cc
    command_checker.cc
  DEPS ss2d_agent_runtime
  LABELS agent)
