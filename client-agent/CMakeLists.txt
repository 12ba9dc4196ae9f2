# The thin per-player proxy: rcssserver UDP <-> the brain's gRPC session.
#   protocol/  S-expression reader, server message parser, command writer
#   (top)      UDP socket, brain client, decision loop, fallback, main
add_subdirectory(protocol)
add_subdirectory(runtime)
