#include "service/world/perception/truth_substitution.h"

#include <vector>

#include "absl/strings/numbers.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/str_join.h"
#include "absl/strings/str_split.h"
#include "absl/strings/strip.h"

namespace ss2d {
namespace {

// The true player an estimated one stands for: the same unum when it is
// known, else the nearest within 3 m; nullptr when there is none.
const PlayerState* TruePlayerOf(const PlayerState& estimated,
                                const std::vector<PlayerState>& truth) {
  const PlayerState* best = nullptr;
  double best_dist = 3.0;
  for (const PlayerState& t : truth) {
    if (estimated.unum > 0) {
      if (t.unum == estimated.unum) return &t;
      continue;
    }
    const double d = t.pos.Dist(estimated.pos);
    if (d < best_dist) {
      best_dist = d;
      best = &t;
    }
  }
  return best;
}

// Every part by name, in ToString's order.
struct NamedPart {
  const char* name;
  bool TruthParts::*field;
};
constexpr NamedPart kParts[] = {
    {"self", &TruthParts::self},
    {"ball", &TruthParts::ball},
    {"teammates", &TruthParts::teammates},
    {"opponents", &TruthParts::opponents},
    {"opponent_types", &TruthParts::opponent_types},
    {"tracked_teammates", &TruthParts::tracked_teammates},
    {"tracked_opponents", &TruthParts::tracked_opponents},
    {"missing_teammates", &TruthParts::missing_teammates},
    {"missing_opponents", &TruthParts::missing_opponents},
    {"fresh_teammates", &TruthParts::fresh_teammates},
    {"fresh_opponents", &TruthParts::fresh_opponents},
    {"numbered_teammates", &TruthParts::numbered_teammates},
    {"numbered_opponents", &TruthParts::numbered_opponents},
    {"motion_teammates", &TruthParts::motion_teammates},
    {"motion_opponents", &TruthParts::motion_opponents},
};

}  // namespace

std::string TruthParts::ToString() const {
  std::vector<std::string> names;
  for (const NamedPart& p : kParts) {
    if (this->*p.field) names.push_back(p.name);
  }
  if (tracked_min_count > 0) names.push_back(absl::StrCat("tracked_min_count=", tracked_min_count));
  if (tracked_max_count >= 0) {
    names.push_back(absl::StrCat("tracked_max_count=", tracked_max_count));
  }
  if (tracked_max_ball_dist > 0.0) {
    names.push_back(absl::StrCat("tracked_max_ball_dist=", tracked_max_ball_dist));
  }
  if (tracked_min_ball_dist > 0.0) {
    names.push_back(absl::StrCat("tracked_min_ball_dist=", tracked_min_ball_dist));
  }
  if (tracked_min_err > 0.0) names.push_back(absl::StrCat("tracked_min_err=", tracked_min_err));
  if (tracked_max_err >= 0.0) names.push_back(absl::StrCat("tracked_max_err=", tracked_max_err));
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
      continue;
    }
    if (const size_t eq = name.find('='); eq != absl::string_view::npos) {
      const absl::string_view key = absl::StripAsciiWhitespace(name.substr(0, eq));
      const absl::string_view value = absl::StripAsciiWhitespace(name.substr(eq + 1));
      double number = 0.0;
      if (!absl::SimpleAtod(value, &number) || !(number >= 0.0)) {
        return absl::InvalidArgumentError(
            absl::StrCat("truth scope '", name, "': the value must be a number >= 0"));
      }
      if (key == "tracked_min_count") {
        parts.tracked_min_count = static_cast<int>(number);
      } else if (key == "tracked_max_count") {
        parts.tracked_max_count = static_cast<int>(number);
      } else if (key == "tracked_max_ball_dist") {
        parts.tracked_max_ball_dist = number;
      } else if (key == "tracked_min_ball_dist") {
        parts.tracked_min_ball_dist = number;
      } else if (key == "tracked_min_err") {
        parts.tracked_min_err = number;
      } else if (key == "tracked_max_err") {
        parts.tracked_max_err = number;
      } else {
        return absl::InvalidArgumentError(
            absl::StrCat("truth scope '", key,
                         "': expected tracked_min_count, tracked_max_count, "
                         "tracked_max_ball_dist, tracked_min_ball_dist, tracked_min_err or "
                         "tracked_max_err"));
      }
      continue;
    }
    const NamedPart* found = nullptr;
    for (const NamedPart& p : kParts) {
      if (name == p.name) found = &p;
    }
    if (found == nullptr) {
      std::vector<std::string> expected;
      for (const NamedPart& p : kParts) expected.push_back(p.name);
      return absl::InvalidArgumentError(absl::StrCat("truth part '", name, "': expected ",
                                                     absl::StrJoin(expected, ", "), " or all"));
    }
    parts.*(found->field) = true;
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
  // Whether tracked_* / motion_* apply to an estimated player (their
  // scopes, on the estimate's pos_count and ball).
  auto in_scope = [&parts, &state](const PlayerState& p) {
    if (p.pos_count < parts.tracked_min_count) return false;
    if (parts.tracked_max_count >= 0 && p.pos_count > parts.tracked_max_count) return false;
    if (parts.tracked_min_ball_dist > 0.0 &&
        p.pos.Dist(state.ball.pos) < parts.tracked_min_ball_dist) {
      return false;
    }
    return parts.tracked_max_ball_dist <= 0.0 ||
           p.pos.Dist(state.ball.pos) <= parts.tracked_max_ball_dist;
  };
  auto error_in_scope = [&parts](const PlayerState& p, const PlayerState& t) {
    const double err = p.pos.Dist(t.pos);
    return err >= parts.tracked_min_err &&
           (parts.tracked_max_err < 0.0 || err <= parts.tracked_max_err);
  };
  auto true_places = [&in_scope, &error_in_scope](const std::vector<PlayerState>& true_players,
                                                  std::vector<PlayerState>& players,
                                                  bool with_pos) {
    for (PlayerState& p : players) {
      if (!in_scope(p)) continue;
      if (const PlayerState* t = TruePlayerOf(p, true_players); t && error_in_scope(p, *t)) {
        if (with_pos) p.pos = t->pos;
        p.vel = t->vel;
        p.body = t->body;
      }
    }
  };
  // The true players nobody in the estimate stands for (the estimated
  // players matched first).
  auto add_missing = [](const std::vector<PlayerState>& true_players,
                        std::vector<PlayerState>& players) {
    std::vector<char> covered(true_players.size(), 0);
    for (const PlayerState& p : players) {
      if (const PlayerState* t = TruePlayerOf(p, true_players)) {
        covered[static_cast<size_t>(t - true_players.data())] = 1;
      }
    }
    for (size_t i = 0; i < true_players.size(); ++i) {
      if (covered[i]) continue;
      PlayerState p = true_players[i];
      p.pos_count = p.vel_count = p.body_count = 0;
      players.push_back(p);
    }
  };
  auto fresh = [](std::vector<PlayerState>& players) {
    for (PlayerState& p : players) p.pos_count = p.vel_count = p.body_count = 0;
  };
  // Runs before true_places: an unnumbered player is matched by distance
  // from where the estimate has him.
  auto number = [](const std::vector<PlayerState>& true_players,
                   std::vector<PlayerState>& players) {
    std::vector<char> used(12, 0);
    for (const PlayerState& p : players) {
      if (p.unum >= 1 && p.unum <= 11) used[static_cast<size_t>(p.unum)] = 1;
    }
    for (PlayerState& p : players) {
      if (p.unum > 0) continue;
      const PlayerState* t = TruePlayerOf(p, true_players);
      if (t == nullptr || t->unum < 1 || t->unum > 11 || used[static_cast<size_t>(t->unum)]) {
        continue;
      }
      used[static_cast<size_t>(t->unum)] = 1;
      p.unum = t->unum;
      p.type_id = t->type_id;
      p.goalie = t->goalie;
    }
  };
  // One team's parts, in their order: numbers, places / motion, counts,
  // then the missing players.
  struct TeamParts {
    bool all, numbered, tracked, motion, fresh, missing;
  };
  auto substitute_team = [&](const TeamParts& p, const std::vector<PlayerState>& true_players,
                             std::vector<PlayerState>& players) {
    if (p.all) {
      players = true_players;
      return;
    }
    if (p.numbered) number(true_players, players);
    if (p.tracked || p.motion) true_places(true_players, players, p.tracked);
    if (p.fresh) fresh(players);
    if (p.missing) add_missing(true_players, players);
  };
  substitute_team({parts.teammates, parts.numbered_teammates, parts.tracked_teammates,
                   parts.motion_teammates, parts.fresh_teammates, parts.missing_teammates},
                  truth.teammates, state.teammates);
  substitute_team({parts.opponents, parts.numbered_opponents, parts.tracked_opponents,
                   parts.motion_opponents, parts.fresh_opponents, parts.missing_opponents},
                  truth.opponents, state.opponents);
  if (!parts.opponents && parts.opponent_types) {
    for (PlayerState& o : state.opponents) {
      if (const PlayerState* t = TruePlayerOf(o, truth.opponents)) {
        o.type_id = t->type_id;
        o.goalie = t->goalie;
      }
    }
  }
  return true;
}

}  // namespace ss2d
