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

# A real Prometheus server (Debian package `prometheus`) scraping a real
# ss2d-brain fed by the fake rcssserver + ss2d-agent. Registered as one ctest
# (not discovered) so a missing prometheus binary shows as "skipped".
add_executable(prometheus_test prometheus_test.cc fake_rcssserver.cc child_process.cc)
target_include_directories(prometheus_test PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_options(prometheus_test PRIVATE ${SS2D_WARNINGS})
target_compile_definitions(prometheus_test PRIVATE
    SS2D_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/data"
    SS2D_BIN_DIR="${CMAKE_RUNTIME_OUTPUT_DIRECTORY}")
target_link_libraries(prometheus_test PRIVATE absl::status absl::statusor Threads::Threads
                      GTest::gtest GTest::gtest_main)
add_dependencies(prometheus_test ss2d-agent ss2d-brain)
add_test(NAME prometheus_scrape COMMAND prometheus_test)
set_tests_properties(prometheus_scrape PROPERTIES LABELS "prometheus;e2e" TIMEOUT 120
                     SKIP_REGULAR_EXPRESSION "\\[  SKIPPED \\]")

# UdpSocket's wait paths against a plain UDP socket on 127.0.0.1.
ss2d_test(udp_socket_test
  SRCS udp_socket_test.cc
  DEPS ss2d_agent_runtime
  LABELS agent)

# BrainClient's contract against the in-process fake brain (127.0.0.1).
ss2d_test(brain_client_test
  SRCS
    brain_client_test.cc
    fake_brain.cc
  DEPS ss2d_agent_runtime absl::strings Threads::Threads
  LABELS agent)

# The ss2d-coach binary against a scripted server socket (127.0.0.1).
ss2d_test(coach_process_test
  SRCS
    coach_process_test.cc
    child_process.cc
  DEPS absl::status absl::statusor Threads::Threads
  LABELS e2e)
add_dependencies(coach_process_test ss2d-coach)
