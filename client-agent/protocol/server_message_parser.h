// ParseServerMessage: one rcssserver datagram (protocol v18) -> a typed
// ss2d.brain.v1.ServerMessage.
//
// Hand-written over our S-expression reader (sexp.h). Never crashes on any
// input: anything it cannot parse gives an absl::InvalidArgumentError that
// says what and where. Thread-safe (no shared state).
#ifndef SS2D_CLIENT_AGENT_PROTOCOL_SERVER_MESSAGE_PARSER_H_
#define SS2D_CLIENT_AGENT_PROTOCOL_SERVER_MESSAGE_PARSER_H_

#include <string_view>

#include "absl/status/statusor.h"
#include "ss2d/brain/v1/sensors.pb.h"

namespace ss2d::agent {

// `datagram` may carry a trailing NUL. Team names in `see` are passed
// through as the server wrote them (the brain tells ours from theirs).
absl::StatusOr<brain::v1::ServerMessage> ParseServerMessage(std::string_view datagram);

}  // namespace ss2d::agent

#endif  // SS2D_CLIENT_AGENT_PROTOCOL_SERVER_MESSAGE_PARSER_H_
