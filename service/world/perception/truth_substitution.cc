#include "service/world/perception/truth_substitution.h"

#include <vector>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_join.h"
#include "absl/strings/str_split.h"
#include "absl/strings/strip.h"

namespace ss2d {

std::string TruthParts::ToString() const {
  std::vector<std::string> names;
  if (self) names.push_back("self");
  if (ball) names.push_back("ball");
  if (teammates) names.push_back("teammates");
  if (opponents) names.push_back("opponents");
  if (opponent_types) names.push_back("opponent_types");
  return absl::StrJoin(names, ",");
}

absl::StatusOr<TruthParts> ParseTruthParts(std::string_view text) {
  TruthParts parts;
  // Debian's Abseil has its own string_view.
  const absl::string_view all(text.data(), text.size());
  for (absl::string_view name : absl::StrSplit(all, ',', absl::SkipWhitespace())) {
    name = absl::StripAsciiWhitespace(name);
    if (name == "all") {
      parts.self = parts.ball = parts.teammates = parts.opponents = true;
    } else if (name == "self") {
      parts.self = true;
    } else if (name == "ball") {
      parts.ball = true;
    } else if (name == "teammates") {
      parts.teammates = true;
    } else if (name == "opponents") {
      parts.opponents = true;
    } else if (name == "opponent_types") {
      parts.opponent_types = true;
    } else {
      return absl::InvalidArgumentError(
          absl::StrCat("truth part '", name,
                       "': expected self, ball, teammates, opponents, opponent_types or all"));
    }
  }
  return parts;
}

bool SubstituteTruth(const WorldState& truth, const TruthParts& parts, WorldState& state) {
  if (truth.cycle != state.cycle) return false;
  if (parts.self) {
    state.self.pos = truth.self.pos;
    state.self.vel = truth.self.vel;
    state.self.body = truth.self.body;
    state.self.neck = truth.self.neck;
    state.self.pos_count = 0;
    state.self.localized = true;
  }
  if (parts.ball) state.ball = truth.ball;
  if (parts.teammates) state.teammates = truth.teammates;
  if (parts.opponents) {
    state.opponents = truth.opponents;
  } else if (parts.opponent_types) {
    for (PlayerState& o : state.opponents) {
      const PlayerState* match = nullptr;
      double best = 3.0;
      for (const PlayerState& t : truth.opponents) {
        if (o.unum > 0 ? t.unum == o.unum : t.pos.Dist(o.pos) < best) {
          match = &t;
          if (o.unum > 0) break;
          best = t.pos.Dist(o.pos);
        }
      }
      if (match != nullptr) {
        o.type_id = match->type_id;
        o.goalie = match->goalie;
      }
    }
  }
  return true;
}

}  // namespace ss2d
