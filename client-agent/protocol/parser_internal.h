// Shared pieces of the server message parser (server_message_parser.cc,
// see_parser.cc, body_parser.cc, param_parser.cc). Not a public API.
//
// Every function takes the whole message list, e.g. (see 12 ...), checks
// shapes before indexing, and reports failures as InvalidArgumentError with
// the offset of the offending node.
#ifndef SS2D_CLIENT_AGENT_PROTOCOL_PARSER_INTERNAL_H_
#define SS2D_CLIENT_AGENT_PROTOCOL_PARSER_INTERNAL_H_

#include <cstddef>
#include <string_view>

#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include "client-agent/protocol/sexp.h"
#include "google/protobuf/message.h"
#include "ss2d/brain/v1/sensors.pb.h"

// Status plumbing local to the parser files.
#define SS2D_PARSER_CONCAT_INNER(a, b) a##b
#define SS2D_PARSER_CONCAT(a, b) SS2D_PARSER_CONCAT_INNER(a, b)
#define SS2D_RETURN_IF_ERROR(expr)             \
  do {                                         \
    const absl::Status ss2d_status = (expr);   \
    if (!ss2d_status.ok()) return ss2d_status; \
  } while (false)
#define SS2D_ASSIGN_OR_RETURN(lhs, expr) \
  SS2D_ASSIGN_OR_RETURN_IMPL(SS2D_PARSER_CONCAT(ss2d_statusor_, __LINE__), lhs, expr)
#define SS2D_ASSIGN_OR_RETURN_IMPL(statusor, lhs, expr) \
  auto statusor = (expr);                               \
  if (!statusor.ok()) return statusor.status();         \
  lhs = *std::move(statusor)

namespace ss2d::agent::internal {

// No upper bound for ExpectList.
inline constexpr size_t kAnySize = static_cast<size_t>(-1);

// The atom at list[0], or "" when there is none.
std::string_view Head(SexpNode list);

// OK when `node` is a list whose size is in [min_size, max_size].
absl::Status ExpectList(SexpNode node, size_t min_size, size_t max_size, std::string_view what);

// list[i] as a number; an error when i is out of range or not a number.
absl::StatusOr<double> NumberAt(SexpNode list, size_t i);
absl::StatusOr<int> IntegerAt(SexpNode list, size_t i);

// The source text from list[first] through the last child ("" if none).
std::string_view SourceFrom(SexpNode list, size_t first);

// A message payload: a quoted string's contents, or the raw source of
// everything from list[first] on (an atom, or a CLANG S-expression).
std::string_view PayloadFrom(SexpNode list, size_t first);

absl::StatusOr<brain::v1::Side> SideOf(SexpNode atom);
absl::StatusOr<brain::v1::ViewQuality> ViewQualityOf(SexpNode atom);
absl::StatusOr<brain::v1::ViewWidth> ViewWidthOf(SexpNode atom);

// (arm (movable N) (expires N) (target D A) (count N)).
absl::Status ParseArm(SexpNode arm, brain::v1::ArmState* out);

absl::Status ParseSenseBody(SexpNode message, brain::v1::SenseBody* out);
absl::Status ParseFullState(SexpNode message, brain::v1::FullState* out);
absl::Status ParseSee(SexpNode message, brain::v1::See* out);
absl::Status ParseHear(SexpNode message, brain::v1::Hear* out);

// (server_param|player_param|player_type (name value)...) onto `out`'s
// fields by name through protobuf reflection (double, float, int32, int64,
// bool and string fields). Names without a field, and values that do not
// fit the field's type, go into the `unknown` map as text.
absl::Status ParseParams(SexpNode message, google::protobuf::Message* out);

}  // namespace ss2d::agent::internal

#endif  // SS2D_CLIENT_AGENT_PROTOCOL_PARSER_INTERNAL_H_
