# service/serving: the gRPC session service, session registry, request checks,
# and the operations side: admin service, metrics, Prometheus endpoint, trace.
ss2d_library(ss2d_serving
  SRCS
    admin_service.cc
    brain_service.cc
    decision_trace.cc
    executor.cc
    metrics.cc
    metrics_http_server.cc
    model_factory.cc
    prometheus_text.cc
    proto_convert.cc
    recording_reader.cc
    request_validator.cc
    server.cc
    session.cc
    session_recorder.cc
    session_registry.cc
    team_state.cc
  DEPS ss2d_world ss2d_perception ss2d_behavior ss2d_strategy ss2d_proto ss2d_params
    absl::flags absl::status absl::statusor absl::strings absl::synchronization absl::time
    absl::flat_hash_map absl::hash absl::any_invocable gRPC::grpc++ gRPC::grpc++_reflection Threads::Threads)
# The project version in the recordings' headers.
set_source_files_properties(session_recorder.cc PROPERTIES
    COMPILE_DEFINITIONS SS2D_VERSION="${PROJECT_VERSION}")
