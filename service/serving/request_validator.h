// request_validator: checks every AgentMessage before the brain acts on it.
//
// Two layers:
//  * ValidateMessageFields walks any message with protobuf reflection
//    (nested and repeated fields, maps included): every double/float must be
//    finite, strings and repeated fields must stay within the limits.
//  * ValidateHello / ValidateDecisionRequest add the semantic rules (team
//    name, unum, side, protocol version, counts, deadline), and
//    StreamValidator the per-stream ones (the first message is a Hello,
//    decision sequences increase).
// A failure is absl::InvalidArgumentError whose message names the exact
// field, e.g. "decision.messages[3].see.players[2].distance is NaN".
//
// The free functions are pure and thread-safe. A StreamValidator holds one
// stream's state and is not thread-safe (one per stream, used by the
// stream's read path only).
#ifndef SS2D_SERVICE_SERVING_REQUEST_VALIDATOR_H_
#define SS2D_SERVICE_SERVING_REQUEST_VALIDATOR_H_

#include <cstddef>
#include <cstdint>
#include <optional>

#include "absl/status/status.h"
#include "absl/strings/string_view.h"
#include "google/protobuf/message.h"
#include "ss2d/brain/v1/session.pb.h"

namespace ss2d::serving {

struct ValidationLimits {
  // Accepted Hello.protocol_version range (the schema is rcssserver v18).
  int min_protocol_version = 14;
  int max_protocol_version = 19;
  // DecisionRequest.messages.
  int max_messages_per_request = 64;
  // See.players.
  int max_players_per_see = 64;
  // InitParams.player_types.
  int max_player_types = 64;
  // Any other repeated field (markers, fullstate players, counts, ...).
  int max_repeated_entries = 128;
  // Map fields (the `unknown` parameter maps).
  int max_map_entries = 1024;
  // Any string or bytes field.
  size_t max_string_bytes = 8 * 1024;
  // Hello.match_id and Hello.strategy.
  size_t max_id_bytes = 64;
  // DecisionRequest.deadline_ms must be in [0, max_deadline_ms].
  int max_deadline_ms = 60'000;
};

// Finite numbers and bounded sizes everywhere in `message`. `path` names
// `message` in reasons ("" for a root, whose fields then start the path).
absl::Status ValidateMessageFields(const google::protobuf::Message& message, absl::string_view path,
                                   const ValidationLimits& limits);

// All rules for one Hello / DecisionRequest (fields included). `path` as above.
absl::Status ValidateHello(const brain::v1::Hello& hello, const ValidationLimits& limits,
                           absl::string_view path = "hello");
absl::Status ValidateDecisionRequest(const brain::v1::DecisionRequest& request,
                                     const ValidationLimits& limits,
                                     absl::string_view path = "decision");

// The rules of one stream, message by message.
class StreamValidator {
 public:
  explicit StreamValidator(ValidationLimits limits = {}) : limits_(limits) {}

  // OK when `message` may come next on this stream; updates the stream state
  // only when it is accepted.
  absl::Status Check(const brain::v1::AgentMessage& message);

  bool hello_seen() const { return hello_seen_; }

 private:
  ValidationLimits limits_;
  bool hello_seen_ = false;
  std::optional<uint64_t> last_sequence_;
};

}  // namespace ss2d::serving

#endif  // SS2D_SERVICE_SERVING_REQUEST_VALIDATOR_H_
