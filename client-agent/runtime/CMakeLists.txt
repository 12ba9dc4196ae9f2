# client-agent/runtime: the proxy's runtime (UDP socket, server connection,
# brain client, decision loop, fallback, stats) and the ss2d-agent binary.
ss2d_library(ss2d_agent_runtime
  SRCS
    agent.cc
    brain_client.cc
    decision_loop.cc
    fallback_policy.cc
    log.cc
    server_connection.cc
    stats.cc
    udp_socket.cc
  DEPS
    ss2d_protocol
    ss2d_proto
    absl::status
    absl::statusor
    absl::strings
    absl::str_format
    Threads::Threads)

ss2d_executable(ss2d-agent SRCS main.cc DEPS ss2d_agent_runtime absl::flags_parse
                absl::synchronization)
