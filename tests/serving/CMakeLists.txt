# tests/serving: request checks, conversion, registry, and the gRPC server
# in-process (127.0.0.1, port 0) with real clients.
ss2d_test(serving_test
  SRCS
    proto_convert_test.cc
    request_validator_test.cc
    session_registry_test.cc
    server_test.cc
    transcript_replay_test.cc
  DEPS ss2d_serving ss2d_protocol
  LABELS serving)
# BrainBinaryTest runs the real binary.
add_dependencies(serving_test ss2d-brain)
