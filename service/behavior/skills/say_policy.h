// SayPolicy: what to `say` this cycle so teammates hear the ball.
//
// When self kicks, it says the ball with its velocity right after the kick
// (a pass message with receiver and target for passes); otherwise, when it
// sees the ball well (seen this cycle, within max_ball_dist) and no
// teammate it knows is nearer the ball, it says the ball state and its own
// distance to the ball (how good the estimate is). Listeners
// (PerceptionWorldModel) advance a heard state by one step and intersect
// it with their own see (BallTracker::OnHeard). Messages come
// from the perception say codec (EncodeSay). Pure function; thread-safe.
#ifndef SS2D_SERVICE_BEHAVIOR_SKILLS_SAY_POLICY_H_
#define SS2D_SERVICE_BEHAVIOR_SKILLS_SAY_POLICY_H_

#include <optional>
#include <string>

#include "service/behavior/skills/decision_context.h"

namespace ss2d {

struct SayOptions {
  // Say the seen ball only within this distance (metres; the ball's
  // distance noise grows with distance, about 10 % at 20 m).
  double max_ball_dist = 20.0;
  // Every n-th cycle at most when not kicking (each listener hears one
  // teammate message per cycle, hear_max = 1).
  int interval = 1;
};

// What self did with the ball this cycle, if anything.
struct KickReport {
  Vector2D ball_vel_after;
  // A pass: receiver unum (0 for none) and target.
  int receiver = 0;
  Vector2D target;
};

std::optional<std::string> DecideSay(const DecisionContext& ctx,
                                     const std::optional<KickReport>& kick,
                                     const SayOptions& options = {});

}  // namespace ss2d

#endif  // SS2D_SERVICE_BEHAVIOR_SKILLS_SAY_POLICY_H_
