#include "service/world/opponent_types_message.h"

namespace ss2d {
namespace {

constexpr std::string_view kPrefix = "ot ";
constexpr std::string_view kDigits = "0123456789abcdefghijklmnopqrstuvwxyz";

std::string_view Strip(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '"')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '"')) s.remove_suffix(1);
  return s;
}

}  // namespace

std::string EncodeOpponentTypes(const std::array<int, 12>& types) {
  std::string out(kPrefix);
  for (int unum = 1; unum <= 11; ++unum) {
    const int t = types[static_cast<size_t>(unum)];
    out.push_back(t >= 0 && t < static_cast<int>(kDigits.size()) ? kDigits[static_cast<size_t>(t)]
                                                                 : '-');
  }
  return out;
}

absl::StatusOr<std::array<int, 12>> DecodeOpponentTypes(std::string_view payload) {
  std::string_view s = Strip(payload);
  constexpr std::string_view kWrapper = "(freeform";
  if (s.substr(0, kWrapper.size()) == kWrapper) {
    if (s.back() != ')') return absl::InvalidArgumentError("unclosed (freeform");
    s = Strip(s.substr(kWrapper.size(), s.size() - kWrapper.size() - 1));
  }
  if (s.substr(0, kPrefix.size()) != kPrefix)
    return absl::InvalidArgumentError("not an opponent-types message");
  s.remove_prefix(kPrefix.size());
  if (s.size() != 11) return absl::InvalidArgumentError("want 11 type characters");
  std::array<int, 12> types;
  types.fill(-1);
  for (size_t i = 0; i < 11; ++i) {
    if (s[i] == '-') continue;
    const size_t id = kDigits.find(s[i]);
    if (id == std::string_view::npos)
      return absl::InvalidArgumentError(std::string("bad type character '") + s[i] + "'");
    types[i + 1] = static_cast<int>(id);
  }
  return types;
}

}  // namespace ss2d
