// GoToPoint: the body command that brings self to a point, from the exact
// body model (PlayerModel): the turn moment that rotates the body by the
// wanted angle at the current speed (moment = angle * (1 + inertia *
// speed)), forward dashes with just the power needed near the target, a
// sideways/oblique dash (dash dir) for small corrections close by, and a
// backward dash for short runs behind the player.
//
// Pure functions; thread-safe.
#ifndef SS2D_SERVICE_BEHAVIOR_SKILLS_GO_TO_POINT_H_
#define SS2D_SERVICE_BEHAVIOR_SKILLS_GO_TO_POINT_H_

#include <optional>

#include "service/action/player_commands.h"
#include "service/physics/player_model.h"
#include "service/world/world_state.h"

namespace ss2d {

struct GoToPointOptions {
  // Arrived when the inertia point is within this of the target (metres).
  double dist_thr = 1.0;
  // Dash forward when the target is within this of the body direction
  // (widened to the arrival circle's half-angle near the target; degrees).
  double angle_thr = 12.0;
  // Within this distance, correct with an oblique dash (dash dir = the
  // target's direction, rounded to dash_angle_step) instead of turning; the
  // dash is weaker off the body (side_dash_rate 0.4 at 90 deg).
  double omni_dash_dist = 2.0;
  // Dash backward (dir 180) when the target is this close behind (|angle|
  // > 180 - back_angle).
  double back_dash_dist = 3.0;
  double back_angle = 45.0;
  // The most power to use (the stamina policy lowers it further).
  double max_power = 100.0;
  // Within this distance (beyond omni_dash_dist), also dash obliquely when
  // the dash direction's rate (DashDirRate) is at least wide_omni_min_rate
  // (0.7: within 45 deg of the body or of its back) instead of turning: a
  // turn is a cycle without progress, and a target that moves (a mark
  // spot) keeps asking for new turns. 0: off.
  double wide_omni_dash_dist = 0.0;
  double wide_omni_min_rate = 0.7;
};

// The command for this cycle, or nullopt when already there.
std::optional<BodyCmd> GoToPoint(const PlayerModel& model, const SelfState& self,
                                 const Vector2D& target, const GoToPointOptions& options);

// A turn so that the body faces `target` after this cycle (exact moment
// for the current speed; one turn may fall short at high speed).
TurnCmd TurnTo(const PlayerModel& model, const SelfState& self, const Vector2D& target);
// A turn to the global body direction `dir_deg`.
TurnCmd TurnToAngle(const PlayerModel& model, const SelfState& self, double dir_deg);

// The body direction after `cmd` (a turn rotates the body; others keep it).
double BodyAfter(const PlayerModel& model, const SelfState& self, const BodyCmd& cmd);

}  // namespace ss2d

#endif  // SS2D_SERVICE_BEHAVIOR_SKILLS_GO_TO_POINT_H_
