// TruthSubstitution: an ablation for research runs -- which part of the
// perceived world costs the team the most?
//
// When the server also sends `fullstate` (server::fullstate_l/_r) to a
// session in perception mode, the perception model keeps it as ground truth
// (WorldModel::ground_truth) and, by default, never decides on it. With
// TruthParts set, the chosen parts of the decision's WorldState are taken from
// that ground truth instead of from the perception estimate, while every
// tracker keeps running on what the player perceives:
//   self       position, velocity, body and neck angles
//   ball       position and velocity (pos_count / vel_count 0)
//   teammates  every teammate (without self), with uniform numbers and types
//   opponents  every opponent, with uniform numbers and types
//   opponent_types  only the player type (and goalie flag) of each
//              estimated opponent: by uniform number, else from the nearest
//              true opponent within 3 m (a player never learns them from
//              the server; helios-base's coach tells its players)
//   tracked_teammates, tracked_opponents  only the players in the
//              estimate, each given the true position, velocity and body of
//              the player it stands for (found as for opponent_types):
//              who is in the picture, the numbers and the pos_counts stay
//              the estimate's; one nobody stands for is left as it is. With
//              teammates / opponents the part is not used.
//   missing_teammates, missing_opponents  the true players nobody in the
//              estimate stands for are added (pos_count 0), after the
//              tracked_* substitution; the estimate's players are kept.
//   fresh_teammates, fresh_opponents  the estimate's players (before any
//              missing_* are added) get pos_count, vel_count and body_count
//              0, as if all were seen this cycle: neither the decisions'
//              staleness charges nor the neck's weighting see a stale player
//              (the neck's choice changes what is perceived next); where he
//              is stays the estimate's (or tracked_*'s).
//   motion_teammates, motion_opponents  as tracked_*, but only the true
//              velocity and body: the positions stay the estimate's. With
//              tracked_* the part is not used.
//   numbered_teammates, numbered_opponents  an estimated player without a
//              uniform number takes the number (and type, goalie flag) of
//              the true player he stands for (the nearest within 3 m) when no
//              other estimated player has that number.
// Scopes of tracked_* and motion_* (items "key=value" in the list; a
// player outside them keeps the estimate's place and motion):
//   tracked_min_count=N  only players with pos_count >= N (default 0)
//   tracked_max_count=N  only players with pos_count <= N (default: any)
//   tracked_max_ball_dist=D  only players within D metres of the
//              decision's ball (the estimate's, or the true one with
//              `ball`; default 0: any distance)
//   tracked_min_ball_dist=D  only players D metres or more from that ball
//              (default 0: any distance), so near and far can be split
//   tracked_min_err=D  only players whose estimated place is D metres or
//              more from the true player he stands for (default 0)
//   tracked_max_err=D  only players within D metres of him (default: any)
// so the cost of the error can be split by staleness, by place and by size.
// The offside and defense lines are then computed from the substituted state.
// The substitution happens only when the truth is of the same cycle as the
// estimate; otherwise the estimate is left alone.
//
// ParseTruthParts reads a comma-separated list of the part names and scopes
// above, or "all" (the first four), or "" (none); anything else (an unknown
// name, a scope value that is not a number >= 0) is an InvalidArgument
// error naming it.
#ifndef SS2D_SERVICE_WORLD_PERCEPTION_TRUTH_SUBSTITUTION_H_
#define SS2D_SERVICE_WORLD_PERCEPTION_TRUTH_SUBSTITUTION_H_

#include <string>
#include <string_view>

#include "absl/status/statusor.h"
#include "service/world/world_state.h"

namespace ss2d {

struct TruthParts {
  bool self = false;
  bool ball = false;
  bool teammates = false;
  bool opponents = false;
  bool opponent_types = false;
  bool tracked_teammates = false;
  bool tracked_opponents = false;
  bool missing_teammates = false;
  bool missing_opponents = false;
  bool fresh_teammates = false;
  bool fresh_opponents = false;
  bool numbered_teammates = false;
  bool numbered_opponents = false;
  bool motion_teammates = false;
  bool motion_opponents = false;
  // Scopes of tracked_* / motion_*.
  int tracked_min_count = 0;
  int tracked_max_count = -1;          // -1: no upper bound
  double tracked_max_ball_dist = 0.0;  // 0: any distance
  double tracked_min_ball_dist = 0.0;  // 0: any distance
  double tracked_min_err = 0.0;
  double tracked_max_err = -1.0;  // -1: no upper bound

  bool any() const {
    return self || ball || teammates || opponents || opponent_types || tracked_teammates ||
           tracked_opponents || missing_teammates || missing_opponents || fresh_teammates ||
           fresh_opponents || numbered_teammates || numbered_opponents || motion_teammates ||
           motion_opponents;
  }
  // The parts as ParseTruthParts reads them ("" when none).
  std::string ToString() const;
};

absl::StatusOr<TruthParts> ParseTruthParts(std::string_view text);

// Replaces the parts of `state` that `parts` names with `truth`'s. Returns
// false (and changes nothing) when `truth` is of another cycle.
bool SubstituteTruth(const WorldState& truth, const TruthParts& parts, WorldState& state);

}  // namespace ss2d

#endif  // SS2D_SERVICE_WORLD_PERCEPTION_TRUTH_SUBSTITUTION_H_
