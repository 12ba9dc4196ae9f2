#include "service/serving/request_validator.h"

#include <cmath>
#include <string>

#include "absl/strings/ascii.h"
#include "absl/strings/escaping.h"
#include "absl/strings/str_cat.h"
#include "google/protobuf/descriptor.h"
#include "google/protobuf/reflection.h"

namespace ss2d::serving {
namespace {

namespace pb = ::ss2d::brain::v1;
using google::protobuf::FieldDescriptor;
using google::protobuf::Message;
using google::protobuf::Reflection;

std::string Join(absl::string_view path, absl::string_view field) {
  return path.empty() ? std::string(field) : absl::StrCat(path, ".", field);
}

// A short, printable quote of untrusted text for a reason.
std::string Quote(absl::string_view text) {
  constexpr size_t kMaxQuoted = 32;
  std::string quoted = absl::CHexEscape(text.substr(0, kMaxQuoted));
  return absl::StrCat("\"", quoted, text.size() > kMaxQuoted ? "\"..." : "\"");
}

absl::Status CheckNumber(double value, const std::string& path) {
  if (std::isnan(value)) return absl::InvalidArgumentError(absl::StrCat(path, " is NaN"));
  if (std::isinf(value)) {
    return absl::InvalidArgumentError(absl::StrCat(path, value > 0 ? " is +inf" : " is -inf"));
  }
  return absl::OkStatus();
}

int RepeatedLimit(const FieldDescriptor& field, const ValidationLimits& limits) {
  if (field.is_map()) return limits.max_map_entries;
  const std::string& name = field.full_name();
  if (name == "ss2d.brain.v1.DecisionRequest.messages") return limits.max_messages_per_request;
  if (name == "ss2d.brain.v1.See.players") return limits.max_players_per_see;
  if (name == "ss2d.brain.v1.InitParams.player_types") return limits.max_player_types;
  return limits.max_repeated_entries;
}

absl::Status CheckString(const std::string& value, const std::string& path,
                         const ValidationLimits& limits) {
  if (value.size() > limits.max_string_bytes) {
    return absl::InvalidArgumentError(
        absl::StrCat(path, " has ", value.size(), " bytes; at most ", limits.max_string_bytes));
  }
  return absl::OkStatus();
}

absl::Status CheckSingular(const Message& message, const Reflection& reflection,
                           const FieldDescriptor& field, const std::string& path,
                           const ValidationLimits& limits) {
  switch (field.cpp_type()) {
    case FieldDescriptor::CPPTYPE_DOUBLE:
      return CheckNumber(reflection.GetDouble(message, &field), path);
    case FieldDescriptor::CPPTYPE_FLOAT:
      return CheckNumber(static_cast<double>(reflection.GetFloat(message, &field)), path);
    case FieldDescriptor::CPPTYPE_STRING: {
      std::string scratch;
      return CheckString(reflection.GetStringReference(message, &field, &scratch), path, limits);
    }
    case FieldDescriptor::CPPTYPE_MESSAGE:
      return ValidateMessageFields(reflection.GetMessage(message, &field), path, limits);
    default:
      return absl::OkStatus();
  }
}

absl::Status CheckRepeated(const Message& message, const Reflection& reflection,
                           const FieldDescriptor& field, const std::string& path,
                           const ValidationLimits& limits) {
  const int size = reflection.FieldSize(message, &field);
  const int limit = RepeatedLimit(field, limits);
  if (size > limit) {
    return absl::InvalidArgumentError(
        absl::StrCat(path, " has ", size, " entries; at most ", limit));
  }
  for (int i = 0; i < size; ++i) {
    const std::string element = absl::StrCat(path, "[", i, "]");
    absl::Status status;
    switch (field.cpp_type()) {
      case FieldDescriptor::CPPTYPE_DOUBLE:
        status = CheckNumber(reflection.GetRepeatedDouble(message, &field, i), element);
        break;
      case FieldDescriptor::CPPTYPE_FLOAT:
        status = CheckNumber(static_cast<double>(reflection.GetRepeatedFloat(message, &field, i)),
                             element);
        break;
      case FieldDescriptor::CPPTYPE_STRING: {
        std::string scratch;
        status = CheckString(reflection.GetRepeatedStringReference(message, &field, i, &scratch),
                             element, limits);
        break;
      }
      case FieldDescriptor::CPPTYPE_MESSAGE:
        status = ValidateMessageFields(reflection.GetRepeatedMessage(message, &field, i), element,
                                       limits);
        break;
      default:
        break;
    }
    if (!status.ok()) return status;
  }
  return absl::OkStatus();
}

bool IsTeamNameChar(char c) { return absl::ascii_isalnum(c) || c == '_' || c == '-'; }

absl::Status CheckId(const std::string& value, const std::string& path, size_t max_bytes) {
  if (value.size() > max_bytes) {
    return absl::InvalidArgumentError(
        absl::StrCat(path, " has ", value.size(), " bytes; at most ", max_bytes));
  }
  for (char c : value) {
    if (!absl::ascii_isgraph(c)) {
      return absl::InvalidArgumentError(
          absl::StrCat(path, " ", Quote(value), " has a non-printable or space character"));
    }
  }
  return absl::OkStatus();
}

}  // namespace

absl::Status ValidateMessageFields(const Message& message, absl::string_view path,
                                   const ValidationLimits& limits) {
  const Reflection* reflection = message.GetReflection();
  std::vector<const FieldDescriptor*> fields;
  reflection->ListFields(message, &fields);
  for (const FieldDescriptor* field : fields) {
    const std::string field_path = Join(path, field->name());
    absl::Status status = field->is_repeated()
                              ? CheckRepeated(message, *reflection, *field, field_path, limits)
                              : CheckSingular(message, *reflection, *field, field_path, limits);
    if (!status.ok()) return status;
  }
  return absl::OkStatus();
}

absl::Status ValidateHello(const pb::Hello& hello, const ValidationLimits& limits,
                           absl::string_view path) {
  if (absl::Status status = ValidateMessageFields(hello, path, limits); !status.ok()) {
    return status;
  }
  const std::string team = Join(path, "team_name");
  if (hello.team_name().empty() || hello.team_name().size() > 15) {
    return absl::InvalidArgumentError(
        absl::StrCat(team, " has ", hello.team_name().size(), " characters; must be 1..15"));
  }
  for (char c : hello.team_name()) {
    if (!IsTeamNameChar(c)) {
      return absl::InvalidArgumentError(absl::StrCat(team, " ", Quote(hello.team_name()),
                                                     " has a character outside [A-Za-z0-9_-]"));
    }
  }
  if (hello.unum() < 1 || hello.unum() > 11) {
    return absl::InvalidArgumentError(
        absl::StrCat(Join(path, "unum"), " is ", hello.unum(), "; must be 1..11"));
  }
  if (hello.side() != pb::SIDE_LEFT && hello.side() != pb::SIDE_RIGHT) {
    return absl::InvalidArgumentError(absl::StrCat(Join(path, "side"), " is ",
                                                   pb::Side_Name(hello.side()),
                                                   "; must be SIDE_LEFT or SIDE_RIGHT"));
  }
  if (hello.protocol_version() < limits.min_protocol_version ||
      hello.protocol_version() > limits.max_protocol_version) {
    return absl::InvalidArgumentError(
        absl::StrCat(Join(path, "protocol_version"), " is ", hello.protocol_version(), "; must be ",
                     limits.min_protocol_version, "..", limits.max_protocol_version));
  }
  if (absl::Status status = CheckId(hello.match_id(), Join(path, "match_id"), limits.max_id_bytes);
      !status.ok()) {
    return status;
  }
  if (absl::Status status = CheckId(hello.strategy(), Join(path, "strategy"), limits.max_id_bytes);
      !status.ok()) {
    return status;
  }
  if (hello.has_init() && hello.init().has_init()) {
    const pb::InitReply& init = hello.init().init();
    if (init.side() != pb::SIDE_UNKNOWN && init.side() != hello.side()) {
      return absl::InvalidArgumentError(
          absl::StrCat(Join(path, "init.init.side"), " is ", pb::Side_Name(init.side()), " but ",
                       Join(path, "side"), " is ", pb::Side_Name(hello.side())));
    }
    if (init.unum() != 0 && init.unum() != hello.unum()) {
      return absl::InvalidArgumentError(absl::StrCat(Join(path, "init.init.unum"), " is ",
                                                     init.unum(), " but ", Join(path, "unum"),
                                                     " is ", hello.unum()));
    }
  }
  return absl::OkStatus();
}

absl::Status ValidateDecisionRequest(const pb::DecisionRequest& request,
                                     const ValidationLimits& limits, absl::string_view path) {
  if (absl::Status status = ValidateMessageFields(request, path, limits); !status.ok()) {
    return status;
  }
  if (request.cycle() < 0) {
    return absl::InvalidArgumentError(
        absl::StrCat(Join(path, "cycle"), " is ", request.cycle(), "; must be >= 0"));
  }
  if (request.deadline_ms() < 0 || request.deadline_ms() > limits.max_deadline_ms) {
    return absl::InvalidArgumentError(absl::StrCat(Join(path, "deadline_ms"), " is ",
                                                   request.deadline_ms(), "; must be 0..",
                                                   limits.max_deadline_ms));
  }
  return absl::OkStatus();
}

absl::Status StreamValidator::Check(const pb::AgentMessage& message) {
  switch (message.body_case()) {
    case pb::AgentMessage::kHello: {
      if (hello_seen_) {
        return absl::InvalidArgumentError(
            "hello: a stream carries one hello, as its first message");
      }
      if (absl::Status status = ValidateHello(message.hello(), limits_); !status.ok()) {
        return status;
      }
      hello_seen_ = true;
      return absl::OkStatus();
    }
    case pb::AgentMessage::kDecision: {
      if (!hello_seen_) {
        return absl::InvalidArgumentError(
            "decision: the first message of a stream must be a hello");
      }
      const pb::DecisionRequest& request = message.decision();
      if (absl::Status status = ValidateDecisionRequest(request, limits_); !status.ok()) {
        return status;
      }
      if (last_sequence_.has_value() && request.sequence() <= *last_sequence_) {
        return absl::InvalidArgumentError(absl::StrCat("decision.sequence is ", request.sequence(),
                                                       "; must increase (previous ",
                                                       *last_sequence_, ")"));
      }
      last_sequence_ = request.sequence();
      return absl::OkStatus();
    }
    case pb::AgentMessage::kGoodbye: {
      if (!hello_seen_) {
        return absl::InvalidArgumentError("goodbye: the first message of a stream must be a hello");
      }
      return ValidateMessageFields(message.goodbye(), "goodbye", limits_);
    }
    case pb::AgentMessage::BODY_NOT_SET:
      break;
  }
  return absl::InvalidArgumentError("message has no body (hello, decision or goodbye)");
}

}  // namespace ss2d::serving
