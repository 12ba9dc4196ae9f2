#include "service/world/play_mode.h"

#include <cctype>
#include <string_view>

namespace ss2d {
namespace {

struct ModeName {
  std::string_view name;
  GameMode mode;
};

// Server mode names that carry a side suffix (_l / _r), without it. The
// suffix names the team that restarts, except for the offence modes and the
// goal, where it names the offending / scoring team.
constexpr ModeName kSidedModes[] = {
    {"kick_off", GameMode::kKickOff},
    {"kick_in", GameMode::kKickIn},
    {"free_kick", GameMode::kFreeKick},
    {"indirect_free_kick", GameMode::kIndirectFreeKick},
    {"corner_kick", GameMode::kCornerKick},
    {"goal_kick", GameMode::kGoalKick},
    {"goal", GameMode::kGoal},
    {"offside", GameMode::kOffside},
    {"foul_charge", GameMode::kFoulCharge},
    {"foul_push", GameMode::kFoulPush},
    {"back_pass", GameMode::kBackPass},
    {"free_kick_fault", GameMode::kFreeKickFault},
    {"catch_fault", GameMode::kCatchFault},
    {"illegal_defense", GameMode::kIllegalDefense},
    {"goalie_catch_ball", GameMode::kGoalieCatch},
    {"penalty_setup", GameMode::kPenaltySetup},
    {"penalty_ready", GameMode::kPenaltyReady},
    {"penalty_taken", GameMode::kPenaltyTaken},
    {"penalty_miss", GameMode::kPenaltyMiss},
    {"penalty_score", GameMode::kPenaltyScore},
};

constexpr ModeName kPlainModes[] = {
    {"before_kick_off", GameMode::kBeforeKickOff},
    {"time_over", GameMode::kTimeOver},
    {"play_on", GameMode::kPlayOn},
    {"drop_ball", GameMode::kDropBall},
};

bool IsOffence(GameMode m) {
  switch (m) {
    case GameMode::kOffside:
    case GameMode::kFoulCharge:
    case GameMode::kFoulPush:
    case GameMode::kBackPass:
    case GameMode::kFreeKickFault:
    case GameMode::kCatchFault:
    case GameMode::kIllegalDefense:
      return true;
    default:
      return false;
  }
}

bool IsRestart(GameMode m) {
  switch (m) {
    case GameMode::kKickOff:
    case GameMode::kKickIn:
    case GameMode::kFreeKick:
    case GameMode::kIndirectFreeKick:
    case GameMode::kCornerKick:
    case GameMode::kGoalKick:
    case GameMode::kGoalieCatch:
      return true;
    default:
      return false;
  }
}

bool AllDigits(std::string_view s) {
  if (s.empty()) return false;
  for (char c : s) {
    if (!std::isdigit(static_cast<unsigned char>(c))) return false;
  }
  return true;
}

}  // namespace

bool PlayMode::IsOurSetPlay() const {
  if (IsRestart(mode)) return side == ModeSide::kOurs;
  if (IsOffence(mode)) return side == ModeSide::kTheirs;
  return false;
}

bool PlayMode::IsTheirSetPlay() const {
  if (IsRestart(mode)) return side == ModeSide::kTheirs;
  if (IsOffence(mode)) return side == ModeSide::kOurs;
  return false;
}

bool PlayMode::IsStoppage() const { return IsOffence(mode) || mode == GameMode::kGoal; }

bool PlayMode::KickAllowed() const {
  switch (mode) {
    case GameMode::kBeforeKickOff:
    case GameMode::kTimeOver:
    case GameMode::kGoal:
      return false;
    default:
      return !IsOffence(mode);
  }
}

bool PlayMode::CatchAllowed() const {
  return mode == GameMode::kPlayOn || mode == GameMode::kPenaltyTaken;
}

PlayMode ParsePlayMode(std::string_view s, bool our_side_left) {
  for (const ModeName& m : kPlainModes) {
    if (s == m.name) return PlayMode{m.mode, ModeSide::kNone};
  }
  // The referee announces goals as goal_l_N / goal_r_N (N = new score).
  if (s.size() > 7 && s.substr(0, 5) == "goal_" && (s[5] == 'l' || s[5] == 'r') && s[6] == '_' &&
      AllDigits(s.substr(7))) {
    s = s.substr(0, 6);
  }
  if (s.size() < 3 || s[s.size() - 2] != '_') return PlayMode{};
  const char suffix = s.back();
  if (suffix != 'l' && suffix != 'r') return PlayMode{};
  const std::string_view base = s.substr(0, s.size() - 2);
  for (const ModeName& m : kSidedModes) {
    if (base == m.name) {
      const bool left = suffix == 'l';
      return PlayMode{m.mode, left == our_side_left ? ModeSide::kOurs : ModeSide::kTheirs};
    }
  }
  return PlayMode{};
}

}  // namespace ss2d
