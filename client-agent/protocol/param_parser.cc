// server_param, player_param and player_type: (keyword (name value)...)
// mapped onto proto fields by name with protobuf reflection, so the schema
// (proto/ss2d/brain/v1/params.proto) is the only list of parameter names.
#include <cmath>
#include <limits>
#include <string>

#include "client-agent/protocol/parser_internal.h"
#include "google/protobuf/descriptor.h"
#include "google/protobuf/reflection.h"

namespace ss2d::agent::internal {
namespace {

using google::protobuf::FieldDescriptor;
using google::protobuf::Message;
using google::protobuf::Reflection;

// The name of the map<string, string> every parameter message carries.
constexpr char kUnknownField[] = "unknown";

bool ParseBool(std::string_view text, bool* value) {
  if (text == "1" || text == "true" || text == "on") {
    *value = true;
    return true;
  }
  if (text == "0" || text == "false" || text == "off") {
    *value = false;
    return true;
  }
  return false;
}

// Integral doubles such as "3" or "3e+06" fit an integer field too.
bool ParseInteger(std::string_view text, int64_t min, int64_t max, int64_t* value) {
  double parsed = 0.0;
  if (!ParseFiniteDouble(text, &parsed)) return false;
  if (parsed != std::floor(parsed) || parsed < static_cast<double>(min) ||
      parsed > static_cast<double>(max)) {
    return false;
  }
  *value = static_cast<int64_t>(parsed);
  return true;
}

// Sets a singular scalar field from `value`'s text. False when the text
// does not fit the field's type (the caller then records it as unknown).
bool SetScalar(const FieldDescriptor& field, SexpNode value, Message* out) {
  const Reflection& reflection = *out->GetReflection();
  const std::string_view text = value.text();
  if (field.cpp_type() == FieldDescriptor::CPPTYPE_STRING) {
    reflection.SetString(out, &field, std::string(text));
    return true;
  }
  if (!value.is_atom()) return false;
  switch (field.cpp_type()) {
    case FieldDescriptor::CPPTYPE_DOUBLE: {
      double parsed = 0.0;
      if (!ParseFiniteDouble(text, &parsed)) return false;
      reflection.SetDouble(out, &field, parsed);
      return true;
    }
    case FieldDescriptor::CPPTYPE_FLOAT: {
      double parsed = 0.0;
      if (!ParseFiniteDouble(text, &parsed) ||
          std::fabs(parsed) > static_cast<double>(std::numeric_limits<float>::max())) {
        return false;
      }
      reflection.SetFloat(out, &field, static_cast<float>(parsed));
      return true;
    }
    case FieldDescriptor::CPPTYPE_BOOL: {
      bool parsed = false;
      if (!ParseBool(text, &parsed)) return false;
      reflection.SetBool(out, &field, parsed);
      return true;
    }
    case FieldDescriptor::CPPTYPE_INT32: {
      int64_t parsed = 0;
      if (!ParseInteger(text, std::numeric_limits<int32_t>::min(),
                        std::numeric_limits<int32_t>::max(), &parsed)) {
        return false;
      }
      reflection.SetInt32(out, &field, static_cast<int32_t>(parsed));
      return true;
    }
    case FieldDescriptor::CPPTYPE_INT64: {
      // +-2^53: the integers a double represents exactly.
      constexpr int64_t kExact = int64_t{1} << 53;
      int64_t parsed = 0;
      if (!ParseInteger(text, -kExact, kExact, &parsed)) return false;
      reflection.SetInt64(out, &field, parsed);
      return true;
    }
    default:
      return false;
  }
}

// Adds (key, value) to the `unknown` map field, if the message has one.
void AddUnknown(const FieldDescriptor* unknown, std::string_view key, std::string_view value,
                Message* out) {
  if (unknown == nullptr) return;
  const Reflection& reflection = *out->GetReflection();
  Message* entry = reflection.AddMessage(out, unknown);
  const google::protobuf::Descriptor& entry_type = *entry->GetDescriptor();
  const Reflection& entry_reflection = *entry->GetReflection();
  entry_reflection.SetString(entry, entry_type.FindFieldByName("key"), std::string(key));
  entry_reflection.SetString(entry, entry_type.FindFieldByName("value"), std::string(value));
}

}  // namespace

absl::Status ParseParams(SexpNode message, Message* out) {
  const google::protobuf::Descriptor& descriptor = *out->GetDescriptor();
  const FieldDescriptor* unknown = descriptor.FindFieldByName(kUnknownField);
  if (unknown != nullptr && !unknown->is_map()) unknown = nullptr;

  for (size_t i = 1; i < message.size(); ++i) {
    const SexpNode pair = message[i];
    SS2D_RETURN_IF_ERROR(ExpectList(pair, 2, 2, "(name value) parameter"));
    if (!pair[0].is_atom()) return pair[0].Error("expected a parameter name");
    const SexpNode value = pair[1];
    if (value.is_list()) return value.Error("expected a parameter value");
    const std::string_view name = pair[0].text();
    const FieldDescriptor* field = descriptor.FindFieldByName(std::string(name));
    const bool settable = field != nullptr && field != unknown && !field->is_repeated() &&
                          field->cpp_type() != FieldDescriptor::CPPTYPE_MESSAGE &&
                          field->cpp_type() != FieldDescriptor::CPPTYPE_ENUM;
    if (!settable || !SetScalar(*field, value, out)) AddUnknown(unknown, name, value.text(), out);
  }
  return absl::OkStatus();
}

}  // namespace ss2d::agent::internal
