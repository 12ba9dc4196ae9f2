// InterceptSkill: run to where self first controls the moving ball, as the
// InterceptEstimator predicts it (the same turn-then-dash model, so the
// command follows the estimate: turn while the estimate needs turns, then
// dash -- forward, backward for a back-dash intercept, or at the estimate's
// angle to the body when it found an angled dash without a turn -- with
// just the power the remaining distance needs).
//
// Pure function of the context; thread-safe.
#ifndef SS2D_SERVICE_BEHAVIOR_SKILLS_INTERCEPT_SKILL_H_
#define SS2D_SERVICE_BEHAVIOR_SKILLS_INTERCEPT_SKILL_H_

#include "service/action/player_commands.h"
#include "service/behavior/skills/decision_context.h"

namespace ss2d {

struct InterceptSkillOptions {
  // The most power to dash with (the caller's stamina policy may lower it).
  double max_power = 100.0;
  // When the ball comes to self without any dash, face this far ahead of
  // the ball's path toward the opponent goal (turning costs nothing then).
  bool face_goal_while_waiting = true;
  // When the estimate asks for a turn smaller than this (degrees) toward a
  // point farther than the kickable area, dash at that angle instead (the
  // dash loses a little of its rate; a turn loses the whole cycle, and a
  // noisy estimate often asks for a second one). 0: off.
  double small_turn_dash_angle = 0.0;
};

// The body command for this cycle. When the estimate finds no intercept
// within its look-ahead, runs to the ball's resting point.
BodyCmd InterceptCmd(const DecisionContext& ctx, const InterceptSkillOptions& options);

// The point where self intercepts (the ball at the estimate's cycle), or
// the ball's resting point when unreachable.
Vector2D InterceptPoint(const DecisionContext& ctx);

}  // namespace ss2d

#endif  // SS2D_SERVICE_BEHAVIOR_SKILLS_INTERCEPT_SKILL_H_
