# ss2d-admin: command line for BrainAdmin (and local strategy-file checks).
ss2d_executable(ss2d-admin
  SRCS ss2d_admin.cc
  DEPS ss2d_strategy ss2d_proto absl::flags absl::flags_parse absl::flags_usage
    absl::str_format absl::time gRPC::grpc++)
