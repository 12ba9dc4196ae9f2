# The thin per-player proxy: rcssserver UDP <-> the brain's gRPC session.
#   protocol/  S-expression reader, server message parser, command writer
#   runtime/   UDP socket, brain client, decision loop, fallback, main
#   coach/     the online coach (ss2d-coach): player types, (done)
add_subdirectory(protocol)
add_subdirectory(runtime)
add_subdirectory(coach)
