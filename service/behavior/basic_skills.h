// Basic skills: single-cycle body and neck commands that the strategy
// composes — go to a point, kick the ball toward a point, look at the ball.
//
// Each skill reads the player's own state and heterogeneous type and returns
// the command for this cycle, using the server's (noise-free) models: a turn
// moves the body by moment / (1 + inertia_moment * speed); a kick
// accelerates the ball by power * kpr * (1 - 0.25*dir_diff/180 -
// 0.25*gap/kickable_margin). Pure functions; thread-safe.
#ifndef SS2D_SERVICE_BEHAVIOR_BASIC_SKILLS_H_
#define SS2D_SERVICE_BEHAVIOR_BASIC_SKILLS_H_

#include <optional>

#include "service/action/player_commands.h"
#include "service/params/player_type.h"
#include "service/params/server_param.h"
#include "service/world/world_state.h"

namespace ss2d {

struct GoToOptions {
  // Within this distance of the target the player has arrived.
  double dist_thr = 1.0;  // metres
  // Turn first when the target is more than this far off the body; the
  // threshold widens near the target so the arrival circle is hit.
  double angle_thr = 15.0;  // degrees
  double dash_power = 100.0;
  // Below this stamina (share of stamina_max) dash only with what recovers
  // each cycle, to stay clear of the effort/recovery loss threshold.
  double min_stamina_share = 0.35;
};

// The body command that brings `self` toward `target` this cycle, or
// nullopt when it is already within `dist_thr`.
std::optional<BodyCmd> GoToPoint(const SelfState& self, const PlayerType& type,
                                 const ServerParam& sp, const Vector2D& target,
                                 const GoToOptions& options = {});

// A turn that points the body at `target` (clamped to the moment range).
TurnCmd TurnBodyTo(const SelfState& self, const PlayerType& type, const ServerParam& sp,
                   const Vector2D& target);

// The kick-power factor kpr * (1 - 0.25*dir_diff/180 - 0.25*gap/km) for the
// ball at `ball` (0 when it is not kickable).
double KickPowerFactor(const SelfState& self, const PlayerType& type, const ServerParam& sp,
                       const Vector2D& ball);

// A kick that sends the ball (at `ball` with velocity `ball_vel`) toward
// `target` with speed `speed` right after the kick, or as fast as one kick
// can along that line. nullopt when the ball is not kickable.
std::optional<KickCmd> KickTo(const SelfState& self, const PlayerType& type, const ServerParam& sp,
                              const BallState& ball, const Vector2D& target, double speed);

// The first-kick speed that makes the ball cover `dist` and arrive with
// `end_speed` (v = end + dist * (1 - decay)), capped at ball_speed_max.
double PassSpeed(double dist, double end_speed, const ServerParam& sp);

// The turn_neck moment that faces the ball (after the body turns by
// `body_turn` this cycle), keeping the neck in [min_neck, max_neck].
double NeckToPoint(const SelfState& self, const ServerParam& sp, const Vector2D& point,
                   double body_turn = 0.0);

}  // namespace ss2d

#endif  // SS2D_SERVICE_BEHAVIOR_BASIC_SKILLS_H_
