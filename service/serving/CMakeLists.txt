# service/serving: the gRPC session service, session registry, request checks.
ss2d_library(ss2d_serving
  SRCS
    brain_service.cc
    executor.cc
    model_factory.cc
    proto_convert.cc
    request_validator.cc
    server.cc
    session.cc
    session_registry.cc
  DEPS ss2d_world ss2d_perception ss2d_behavior ss2d_proto ss2d_params
    absl::flags absl::status absl::statusor absl::strings absl::synchronization absl::time
    absl::flat_hash_map absl::hash absl::any_invocable gRPC::grpc++ Threads::Threads)
