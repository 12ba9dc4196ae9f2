# client-agent/protocol: rcssserver's S-expression protocol (v18).
#   sexp              bounded S-expression reader
#   server_message_*  server datagram -> ss2d.brain.v1.ServerMessage
#   command_writer    ss2d.brain.v1.PlayerCommands -> command text
ss2d_library(ss2d_protocol
  SRCS
    sexp.cc
    server_message_parser.cc
    body_parser.cc
    see_parser.cc
    param_parser.cc
    command_writer.cc
  DEPS ss2d_proto absl::status absl::statusor absl::strings)
